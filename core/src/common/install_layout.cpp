#include "install_layout.hpp"

#include <system_error>

namespace mrpb {

namespace fs = std::filesystem;

fs::path installedDir(const fs::path& configured_dir) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path to_prefix = fs::path(MRPB_INSTALL_PREFIX).lexically_relative(MRPB_INSTALL_BINDIR);
  const fs::path dir =
      (exe.parent_path() / to_prefix / configured_dir.lexically_relative(MRPB_INSTALL_PREFIX))
          .lexically_normal();
  return fs::is_directory(dir, ec) ? dir : fs::path();
}

}  // namespace mrpb
