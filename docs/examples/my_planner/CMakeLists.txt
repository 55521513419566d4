# A planner plugin built out of mrpb's tree, against an installed mrpb or a build of it:
#   cmake -S . -B build -Dmrpb_DIR=<mrpb prefix>/lib/cmake/mrpb   (or <mrpb build folder>)
#   cmake --build build
cmake_minimum_required(VERSION 3.22)
project(my_planner LANGUAGES CXX)

find_package(mrpb 0.1 REQUIRED)

# A MODULE library libmy_planner.so that links mrpb::planner_api (headers only) and nothing else.
mrpb_add_planner_plugin(my_planner SOURCES my_planner.cpp)
