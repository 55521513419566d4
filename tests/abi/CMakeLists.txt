# planner.h must compile as C99, C++17 and C++20 with -Wall -Wextra -pedantic -Werror, and lay
# out every struct the same way in all three.
add_library(mrpb_abi_c99 OBJECT abi_c99.c)
target_link_libraries(mrpb_abi_c99 PRIVATE mrpb::planner_api)
set_target_properties(mrpb_abi_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(mrpb_abi_c99 PRIVATE -Wall -Wextra -pedantic -Werror)

add_library(mrpb_abi_cxx17 OBJECT abi_cxx17.cpp)
target_link_libraries(mrpb_abi_cxx17 PRIVATE mrpb::planner_api)
set_target_properties(mrpb_abi_cxx17 PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(mrpb_abi_cxx17 PRIVATE -Wall -Wextra -pedantic -Werror)

mrpb_add_test(mrpb_abi_tests SOURCES abi_cxx_test.cpp abi_geometry_test.cpp abi_host_test.cpp
  $<TARGET_OBJECTS:mrpb_abi_c99> $<TARGET_OBJECTS:mrpb_abi_cxx17>)
target_compile_options(mrpb_abi_tests PRIVATE -pedantic -Werror)

# A plugin compiled against the frozen copy of the ABI 1.0 header only (v1_0/mrpb/planner.h,
# never to be edited), not against core/include: an outside author's binary, which the current
# host must keep loading and running.
add_library(test_abi_v1_0 MODULE v1_0_plugin.c)
target_include_directories(test_abi_v1_0 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/v1_0)
target_link_libraries(test_abi_v1_0 PRIVATE m)
set_target_properties(test_abi_v1_0 PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET hidden
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_abi_v1_0 PRIVATE -Wall -Wextra -pedantic -Werror)
mrpb_add_test(mrpb_abi_v1_0_tests SOURCES abi_v1_0_plugin_test.cpp)
target_compile_definitions(mrpb_abi_v1_0_tests PRIVATE
  MRPB_ABI_V1_0_PLUGIN="$<TARGET_FILE:test_abi_v1_0>")
add_dependencies(mrpb_abi_v1_0_tests test_abi_v1_0)

# planner.h against the committed ABI 1.0 baseline (abi_baseline_1.0.dump, made by
# `abi_check.sh dump cc tests/abi/v1_0 tests/abi/abi_baseline_1.0.dump`), and a proof that the
# checker would notice: two deliberate breaks of a copy of the header must be reported.
foreach(mode check selftest)
  add_test(NAME abi_compliance_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi_check.sh ${mode} ${CMAKE_C_COMPILER}
      ${PROJECT_SOURCE_DIR}/core/include ${CMAKE_CURRENT_SOURCE_DIR}/abi_baseline_1.0.dump
      ${CMAKE_CURRENT_BINARY_DIR}/abi_compliance_${mode})
  set_tests_properties(abi_compliance_${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
