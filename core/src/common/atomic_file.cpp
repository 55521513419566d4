#include "atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>
#include <system_error>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

// The pid keeps concurrent writers (parallel episode processes) off each other's temporary file.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void writeAll(const std::filesystem::path& tmp, std::string_view contents) {
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw Error(tmp.string() + ": cannot open for writing");
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(tmp.string() + ": write failed");
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path tmp = temporaryPathFor(path);
  writeAll(tmp, contents);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(path.string() + ": cannot rename the temporary file into place: " + ec.message());
  }
}

}  // namespace mrpb
