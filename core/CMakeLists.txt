# The host, as layer libraries (docs/architecture.md "Layers"): each folder of src/ builds one
# static library mrpb_<layer> whose public headers are in <folder>/include/mrpb/ and reach only
# the targets that link it, so a layer that includes a header of a layer above it (or one it
# does not link) fails to compile. mrpb::core links them all, for the CLI, tests and benchmarks.

# The plugin ABI and the two header-only helpers the shipped plugins include (mrpb/error.hpp,
# mrpb/geometry.hpp): include/mrpb/ holds nothing else, as it is all a plugin sees, in the build
# tree and installed.
add_library(mrpb_planner_api INTERFACE)
add_library(mrpb::planner_api ALIAS mrpb_planner_api)
target_include_directories(mrpb_planner_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(DIRECTORY include/mrpb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_library(mrpb_core INTERFACE)
add_library(mrpb::core ALIAS mrpb_core)
# Scenario code uses Eigen privately; tests have always had it through mrpb::core.
target_link_libraries(mrpb_core INTERFACE Eigen3::Eigen)

# mrpb_add_layer(name SOURCES ... [PUBLIC layers...] [PRIVATE libs...]): the layer library
# mrpb_<name> (alias mrpb::<name>) of the calling folder, with its include/ folder as its public
# headers. PUBLIC names the layers below it whose headers it (or its own headers) include.
function(mrpb_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(mrpb_${name} STATIC ${ARG_SOURCES})
  add_library(mrpb::${name} ALIAS mrpb_${name})
  target_include_directories(mrpb_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(mrpb_${name} PUBLIC mrpb::planner_api ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  mrpb_warnings(mrpb_${name})
  target_link_libraries(mrpb_core INTERFACE mrpb_${name})
endfunction()

# The git revision is read at configure time; `mrpb` records it with every result.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE MRPB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE MRPB_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT MRPB_GIT_REVISION)
  set(MRPB_GIT_REVISION "unknown")
elseif(MRPB_GIT_DIRTY)
  string(APPEND MRPB_GIT_REVISION "-dirty")
endif()

# Bottom to top: a layer's folder is added after those of the layers it links.
foreach(layer common sandbox map sim nav metrics scenario plugin episode view results runner
    analysis reproduce cluster)
  add_subdirectory(src/${layer})
endforeach()

if(NOT MRPB_FUZZ)
  add_subdirectory(src/bench)
  add_subdirectory(cli)
endif()
