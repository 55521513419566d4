// Whole-file writes that readers never see half done: write a temporary file beside the target,
// flush it, then rename it over the target (rename is atomic within one file system).
#pragma once

#include <filesystem>
#include <string_view>

namespace mrpb {

// Throws mrpb::Error naming the file when it cannot be written.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace mrpb
