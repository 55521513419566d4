# The simulator: world (Box2D), pedestrian scripts, simulated laser.
target_sources(mrpb_core PRIVATE pedestrian.cpp world.cpp laser.cpp surface_distance.cpp)
