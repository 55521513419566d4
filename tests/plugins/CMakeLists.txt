# Plugins for tests only; built into tests/plugins, away from the default search path.
set(MRPB_TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
function(mrpb_test_plugin name behaviour id)
  add_library(${name} MODULE misbehaving.c)
  target_link_libraries(${name} PRIVATE mrpb::planner_api)
  target_compile_definitions(${name} PRIVATE MRPB_TEST_BEHAVIOUR="${behaviour}"
    MRPB_TEST_PLANNER_ID="${id}" ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden)
endfunction()
mrpb_test_plugin(test_no_entry NO_ENTRY no_entry MRPB_TEST_NO_ENTRY)
mrpb_test_plugin(test_abi_v2 ABI_V2 abi_v2 MRPB_TEST_ENTRY_V2)
mrpb_test_plugin(test_small_struct SMALL_STRUCT small_struct)
mrpb_test_plugin(test_duplicate_id DUPLICATE_ID pure_pursuit_c)
mrpb_test_plugin(test_crash CRASH test_crash)
mrpb_test_plugin(test_hang HANG test_hang)
mrpb_test_plugin(test_nan NAN_COMMAND test_nan)
mrpb_test_plugin(test_no_command NO_COMMAND test_no_command)
mrpb_test_plugin(test_bad_id BAD_ID bad_id)
mrpb_test_plugin(test_bad_default BAD_DEFAULT bad_default)
mrpb_test_plugin(test_null_fn NULL_FN null_fn)
mrpb_test_plugin(test_twice TWICE twice)
mrpb_test_plugin(test_bad_feature BAD_FEATURE bad_feature)

# Queries every host extension (planner.h's MRPB_HOST_EXT_*) and reports what it got.
add_library(test_host_probe MODULE host_probe.c)
target_link_libraries(test_host_probe PRIVATE mrpb::planner_api)
set_target_properties(test_host_probe PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden)
mrpb_warnings(test_host_probe)

add_library(test_two_planners MODULE two_planners.cpp)
target_link_libraries(test_two_planners PRIVATE mrpb::planner_api)
set_target_properties(test_two_planners PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
mrpb_warnings(test_two_planners)

# Plugins that attack the host (tests of isolation), in a folder of their own: some crash
# whoever loads them, so no in-process test may scan them.
set(MRPB_HOSTILE_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/hostile" PARENT_SCOPE)
set(hostile_plugins "")
function(mrpb_hostile_plugin behaviour id)
  string(TOLOWER "hostile_${behaviour}" name)
  add_library(${name} MODULE hostile.c)
  target_link_libraries(${name} PRIVATE mrpb::planner_api Threads::Threads)
  target_compile_definitions(${name} PRIVATE MRPB_TEST_BEHAVIOUR="${behaviour}"
    MRPB_TEST_PLANNER_ID="${id}" ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/hostile")
  set(hostile_plugins ${hostile_plugins} ${name} PARENT_SCOPE)
endfunction()
foreach(behaviour CREATE_CRASH CREATE_HANG CREATE_NULL STATS_NULL STATS_HUGE FORK FD_SCRIBBLE
    FORGE MEMORY_HOG HUGE_ERROR EXIT_IN_PLAN THREAD LOGGING)
  string(TOLOWER "hostile_${behaviour}" id)
  mrpb_hostile_plugin(${behaviour} ${id})
endforeach()
mrpb_hostile_plugin(LOAD_CRASH hostile_load_crash MRPB_TEST_LOAD_CRASH)
mrpb_hostile_plugin(ENDLESS_ENTRY hostile_endless_entry)
mrpb_hostile_plugin(SHADOW_DWA dwa)            # drives straight, under the id of the real DWA
mrpb_hostile_plugin(REBUILT_V1 rebuilt)        # two builds of one planner: straight ahead,
mrpb_hostile_plugin(NAN_LATER rebuilt)         # then NaN from the third call
set(MRPB_HOSTILE_PLUGINS ${hostile_plugins} PARENT_SCOPE)
