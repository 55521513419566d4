// Episode records as bytes, for the pipe from a suite's worker process to its parent.
#pragma once

#include <string>
#include <string_view>

#include "mrpb/results_db.hpp"

namespace mrpb {

// MessagePack of a JSON-like map; doubles round-trip exactly, infinities and NaN included.
std::string encodeRecord(const EpisodeRecord& record);
// The inverse; the metrics are recomputed from the log with `metrics_def`. Throws mrpb::Error.
EpisodeRecord decodeRecord(std::string_view text, const MetricsDef& metrics_def);

}  // namespace mrpb
