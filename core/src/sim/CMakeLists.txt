# The simulator: world (Box2D), pedestrian scripts, simulated laser.
mrpb_add_layer(sim SOURCES pedestrian.cpp world.cpp laser.cpp surface_distance.cpp obstacle_cells.cpp
  PUBLIC mrpb::common PRIVATE box2d::box2d)
