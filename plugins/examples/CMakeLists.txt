# A planner in plain C, against planner.h alone.
mrpb_add_planner_plugin(mrpb_pure_pursuit_c SOURCES pure_pursuit.c LIBS m)
set_target_properties(mrpb_pure_pursuit_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_definitions(mrpb_pure_pursuit_c PRIVATE _DEFAULT_SOURCE)
