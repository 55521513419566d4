mrpb_add_test(mrpb_plugin_tests SOURCES plugin_loader_test.cpp pure_pursuit_inputs_test.cpp param_schema_test.cpp host_extensions_test.cpp
  stat_slots_test.cpp LIBS ${CMAKE_DL_LIBS} mrpb::plugin_common LAYERS mrpb::plugin)
add_dependencies(mrpb_plugin_tests mrpb_pure_pursuit_c test_no_entry test_abi_v2 test_small_struct
  test_duplicate_id test_crash test_hang test_nan test_two_planners test_bad_id test_bad_default
  test_null_fn test_twice test_bad_feature test_host_probe)
