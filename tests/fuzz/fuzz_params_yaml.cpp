// Planner parameter files: a flat mapping, or {planner, params} as `mrpb sweep` exports.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "mrpb/param_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = mrpb::fuzz::scratch() / "params.yaml";
  mrpb::fuzz::writeFile(file, mrpb::fuzz::bytesOf(data, size));
  std::string planner;
  mrpb::fuzz::acceptCleanErrors([&] { mrpb::loadParamFile(file, &planner); });
  return 0;
}
