// mrpb's own version and the git revision it was built from (recorded with every result).
#pragma once

#include <string_view>

namespace mrpb {

std::string_view version();
std::string_view gitRevision();  // "unknown" when not built from a git checkout

}  // namespace mrpb
