// A results database file: read for the analysis (every episode and metric), then opened as a
// suite would open it (schema checks, then writing its metric registry).
#include <cstdint>
#include <system_error>

#include "fuzz_support.hpp"
#include "mrpb/analysis.hpp"
#include "mrpb/results_db.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = mrpb::fuzz::scratch() / "results.db";
  std::error_code ignored;
  for (const char* suffix : {"-wal", "-shm", "-journal"})
    std::filesystem::remove(file.string() + suffix, ignored);
  mrpb::fuzz::writeFile(file, mrpb::fuzz::bytesOf(data, size));
  mrpb::fuzz::acceptCleanErrors([&] { mrpb::readResults(file); });
  mrpb::fuzz::acceptCleanErrors([&] {
    mrpb::ResultsDb db(file);
    db.doneKeys();
    db.episodeCount();
  });
  return 0;
}
