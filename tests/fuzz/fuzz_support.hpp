// What every fuzz target shares: a private scratch folder for the files an input becomes, and
// the rule that an input may only ever fail with mrpb::Error. Any other exception escapes
// LLVMFuzzerTestOneInput, terminates the process, and libFuzzer keeps the input as a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "mrpb/error.hpp"

namespace mrpb::fuzz {

// A folder of this process's own, made once, kept for the run and removed at its normal end
// (libFuzzer exits through exit() when -max_total_time is up). Never destroyed, so that the
// exit handler may still use it.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path* dir = [] {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mrpb-fuzz-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();
    return new std::filesystem::path(tmpl);
  }();
  static const bool cleanup = std::atexit([] {
                                std::error_code ignored;
                                std::filesystem::remove_all(*dir, ignored);
                              }) == 0;
  (void)cleanup;
  return *dir;
}

inline void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
  std::fclose(f);
}

inline std::string_view bytesOf(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `parse`; a clean mrpb::Error is an accepted outcome for any input.
template <class Parse>
void acceptCleanErrors(Parse parse) {
  try {
    parse();
  } catch (const mrpb::Error&) {
  }
}

}  // namespace mrpb::fuzz
