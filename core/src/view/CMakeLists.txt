# Viewing an episode: frames recorded per plan() call, their file format, and the self-contained
# HTML viewer whose template (viewer.html, viewer.css, viewer.js) is embedded at build time.
find_package(ZLIB REQUIRED)
set(view_assets ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer.css
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js)
set(view_embedded ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
string(REPLACE ";" "|" view_asset_list "${view_assets}")  # a ';' would end the shell command
add_custom_command(OUTPUT ${view_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${view_embedded} -DFILES=${view_asset_list}
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${view_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the viewer's template" VERBATIM)
mrpb_add_layer(view SOURCES frame_recorder.cpp frame_codec.cpp frames_transport.cpp
  viewer_page.cpp ${view_embedded}
  PUBLIC mrpb::episode PRIVATE ZLIB::ZLIB)
target_include_directories(mrpb_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
