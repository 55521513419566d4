include(GoogleTest)

# Where end-to-end tests find the MRPB data; they skip with a message when it is absent.
set(MRPB_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/mrpb")

# mrpb_add_test(name SOURCES ... [LIBS ...] [LAYERS ...]): one GoogleTest binary, each TEST
# registered with CTest. LAYERS: the highest host layers whose headers it includes (default
# mrpb::core, all of them), so a unit test builds against no more of the host than it tests.
function(mrpb_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LAYERS" ${ARGN})
  if(NOT ARG_LAYERS)
    set(ARG_LAYERS mrpb::core)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mrpb_test_support ${ARG_LAYERS} ${ARG_LIBS}
    GTest::gtest_main GTest::gmock)
  mrpb_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MRPB_DATA_DEFAULT=${MRPB_DATA_DEFAULT}")
  target_compile_definitions(${name} PRIVATE MRPB_TEST_PLUGIN_DIR="${MRPB_TEST_PLUGIN_DIR}"
    MRPB_HOSTILE_PLUGIN_DIR="${MRPB_HOSTILE_PLUGIN_DIR}"
    MRPB_PLUGIN_BUILD_DIR="${MRPB_PLUGIN_BUILD_DIR}")
endfunction()

add_subdirectory(plugins)

# Every shipped planner plugin (mrpb_add_planner_plugin lists them), for the tests that load all.
get_property(mrpb_planner_plugins GLOBAL PROPERTY MRPB_PLANNER_PLUGINS)

add_library(mrpb_test_support INTERFACE)
target_include_directories(mrpb_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mrpb_test_support INTERFACE GTest::gtest)

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/e2e ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*
  ${CMAKE_CURRENT_SOURCE_DIR}/abi ${CMAKE_CURRENT_SOURCE_DIR}/layers)
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
