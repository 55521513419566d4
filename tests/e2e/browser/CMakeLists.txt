# The report's index.html in headless Chromium: no console error, every image shown, no table
# wider than the page; a screenshot is kept for a person to look at.
mrpb_add_test(mrpb_browser_tests SOURCES browser_test.cpp)
target_compile_definitions(mrpb_browser_tests PRIVATE MRPB_CLI="$<TARGET_FILE:mrpb>"
  MRPB_CHECK_PAGE="${CMAKE_CURRENT_SOURCE_DIR}/check_page.py")
add_dependencies(mrpb_browser_tests mrpb mrpb_dwa mrpb_pure_pursuit_c)
