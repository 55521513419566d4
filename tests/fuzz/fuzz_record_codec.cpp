// The record a suite's worker sends its parent through a pipe, which a hostile plugin in the
// worker can write. Whatever decodes must encode and decode again to the same record.
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "mrpb/record_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mrpb::fuzz::acceptCleanErrors([&] {
    const mrpb::EpisodeRecord r = mrpb::decodeRecord(mrpb::fuzz::bytesOf(data, size), {});
    const std::string text = mrpb::encodeRecord(r);
    if (mrpb::encodeRecord(mrpb::decodeRecord(text, {})) != text) std::abort();
  });
  return 0;
}
