// Where an installed mrpb finds its own files when the install was moved or made under another
// prefix than the configured one (`cmake --install build --prefix P`): relative to the running
// executable, as <prefix>/bin/mrpb sees <prefix>/lib/mrpb/plugins.
#pragma once

#include <filesystem>

namespace mrpb {

// `configured_dir`, a folder under the configured install prefix, rebased onto the prefix the
// running executable sits in (its folder is taken as that prefix's bin folder). Empty when that
// folder does not exist, i.e. when this program is not an installed one.
std::filesystem::path installedDir(const std::filesystem::path& configured_dir);

}  // namespace mrpb
