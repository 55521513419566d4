#include "mrpb/version.hpp"

namespace mrpb {

std::string_view version() { return MRPB_VERSION; }
std::string_view gitRevision() { return MRPB_GIT_REVISION; }

}  // namespace mrpb
