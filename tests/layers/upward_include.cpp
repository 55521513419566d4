// A source of the sim layer that includes a header of the episode layer, above it. It must not
// compile: the test layers.UpwardIncludeDoesNotCompile builds it and expects the include to fail.
#include "mrpb/episode.hpp"
#include "mrpb/world.hpp"
