cmake_minimum_required(VERSION 3.22)
project(mrpb VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Mobile-robot local-planner benchmark")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MRPB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MRPB_BUILD_BENCHMARKS "Build the Google Benchmark fixtures" ON)
option(MRPB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MRPB_FUZZ "Build only the host's layer libraries and the libFuzzer targets of tests/fuzz (clang)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MrpbWarnings)

if(MRPB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MRPB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRPB_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang")
  endif()
  # Coverage for libFuzzer everywhere; undefined behaviour stops the run like a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where plugins go, so the host finds them in the build tree without configuration.
set(MRPB_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/plugins")
set(MRPB_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/mrpb/plugins")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
include(cmake/CheckBox2DTimerOverride.cmake)
mrpb_check_box2d_timer_override()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of plugin libraries
find_package(Threads REQUIRED)
if(NOT MRPB_FUZZ)
  find_package(benchmark REQUIRED)  # `mrpb bench` is built on Google Benchmark
endif()

add_subdirectory(core)
if(MRPB_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(plugins)
include(MrpbPackage)

if(MRPB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MRPB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
