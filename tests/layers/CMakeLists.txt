# The layers are enforced by the build: a target of the sim layer that includes a header of the
# episode layer does not compile, as the header's folder reaches only targets that link episode.
# Built only by the test (EXCLUDE_FROM_ALL); it passes on the compiler's "file not found" for that
# header (GCC and Clang spellings), not on any other failure.
add_library(mrpb_layer_upward_include OBJECT EXCLUDE_FROM_ALL upward_include.cpp)
target_link_libraries(mrpb_layer_upward_include PRIVATE mrpb::sim)
add_test(NAME layers.UpwardIncludeDoesNotCompile
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target mrpb_layer_upward_include)
set_tests_properties(layers.UpwardIncludeDoesNotCompile PROPERTIES PASS_REGULAR_EXPRESSION
  "mrpb/episode\\.hpp: No such file or directory|'mrpb/episode\\.hpp' file not found")
