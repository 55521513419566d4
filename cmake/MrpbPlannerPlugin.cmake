# mrpb_add_planner_plugin(name SOURCES ... [LIBS ...]): a planner plugin, i.e. a MODULE library
# lib<name>.so that links mrpb::planner_api (headers only), exports nothing but its entry
# function, and installs to <prefix>/lib/mrpb/plugins, where an mrpb installed in the same
# prefix finds it. Used by mrpb's own plugins and, through find_package(mrpb), by anyone's.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(mrpb_add_planner_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mrpb::planner_api ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES PREFIX "lib"
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # planner.hpp uses concepts and std::span; planner.h alone is C99.
  get_property(languages GLOBAL PROPERTY ENABLED_LANGUAGES)
  if(CXX IN_LIST languages)
    target_compile_features(${name} PRIVATE cxx_std_20)
  endif()
  # Inside mrpb's own build: beside the other plugins, with the project's warnings, and in the
  # list of shipped plugins (the global property MRPB_PLANNER_PLUGINS) that the benchmarks and
  # the tests which load every plugin depend on.
  if(MRPB_PLUGIN_BUILD_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${MRPB_PLUGIN_BUILD_DIR}")
    set_property(GLOBAL APPEND PROPERTY MRPB_PLANNER_PLUGINS ${name})
  endif()
  if(COMMAND mrpb_warnings)
    mrpb_warnings(${name})
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mrpb/plugins)
endfunction()
