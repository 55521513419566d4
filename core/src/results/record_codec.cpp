#include "mrpb/record_codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"

namespace mrpb {

namespace {

using limits::kMaxSeed;
using nlohmann::json;

// A record is one episode: its log takes about 150 bytes per planning call, a few MB for MRPB's
// longest episodes. Anything beyond this is refused before it is parsed.
constexpr std::size_t kMaxRecordBytes = std::size_t{256} << 20;

// The record is MessagePack, not JSON text: its doubles travel as their 8 bytes (exact,
// infinities and NaN included). The bulk arrays (the log, the per-call statistics and statuses,
// the reference's points) are binaries of host-order values, one per array, instead of a node per
// number: a record never leaves the machine its worker ran on, and the parent of a one-job suite
// waits for the decoding between episodes.
template <class T>
json binaryOf(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return json::binary(std::move(bytes));
}

json logBinary(const std::vector<LogRow>& log) {
  std::vector<double> values;
  values.reserve(log.size() * kLogFields.size());
  for (const LogRow& r : log)
    for (const LogField& f : kLogFields) values.push_back(r.*f.member);
  return binaryOf(values);
}

json referenceJson(const ReferencePath& r) {
  std::vector<double> points;
  for (const Vec2& p : r.points) points.insert(points.end(), {p.x, p.y});
  return {{"length", r.length},
          {"length_to_goal", r.length_to_goal},
          {"failure", r.failure},
          {"points", binaryOf(points)}};
}

json keyJson(const EpisodeKey& k) {
  return {{"planner_id", k.planner_id}, {"config_id", k.config_id}, {"setup_id", k.setup_id},
          {"scenario", k.scenario},     {"test", k.test},           {"seed", k.seed}};
}

// --- decoding: everything a worker sends is checked, as a hostile plugin may write the pipe.

[[noreturn]] void bad(const std::string& what) { throw Error(what); }

void requireObject(const json& j, const std::string& what) {
  if (!j.is_object()) bad(what + ": expected a map");
}

const json& field(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) bad(std::string("missing field '") + key + "'");
  return *it;
}

const json& array(const json& j, const std::string& what) {
  if (!j.is_array()) bad(what + ": expected a list");
  return j;
}

// A list of exactly n elements.
const json& tuple(const json& j, std::size_t n, const std::string& what) {
  if (!j.is_array() || j.size() != n) bad(what + ": expected a list of " + std::to_string(n));
  return j;
}

std::string text(const json& j, const std::string& what) {
  if (!j.is_string()) bad(what + ": expected a string");
  return j.get<std::string>();
}

double anyReal(const json& j, const std::string& what) {
  if (!j.is_number()) bad(what + ": expected a number");
  return j.get<double>();
}

double finite(const json& j, const std::string& what) {
  const double v = anyReal(j, what);
  if (!std::isfinite(v)) bad(what + ": expected a finite number");
  return v;
}

double positive(const json& j, const std::string& what) {
  const double v = finite(j, what);
  if (!(v > 0.0)) bad(what + ": expected a positive number");
  return v;
}

// A whole JSON number in [lo, hi], without a float-to-int conversion of an unchecked value.
std::int64_t integer(const json& j, std::int64_t lo, std::int64_t hi, const std::string& what) {
  bool ok = false;
  std::int64_t v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    ok = u <= static_cast<std::uint64_t>(hi);
    v = static_cast<std::int64_t>(u);
  } else if (j.is_number_integer()) {
    v = j.get<std::int64_t>();
    ok = true;
  }
  if (!ok || v < lo || v > hi)
    bad(what + ": expected a whole number from " + std::to_string(lo) + " to " +
        std::to_string(hi));
  return v;
}

int count(const json& j, const std::string& what) {
  return static_cast<int>(integer(j, 0, std::numeric_limits<int>::max(), what));
}

// Which log fields must be finite: time, pose, velocity and compute time always are; the
// clearances and distances may be infinite (nothing near) or NaN (not measured).
bool mustBeFinite(std::size_t field_index) { return field_index <= 7; }

// The values of a binary made by binaryOf, a whole number of groups of `group` each.
template <class T>
std::vector<T> valuesOf(const json& j, std::size_t group, const std::string& what) {
  if (!j.is_binary()) bad(what + ": expected binary values");
  const std::vector<std::uint8_t>& bytes = j.get_binary();
  if (bytes.size() % (group * sizeof(T)) != 0)
    bad(what + ": expected a whole number of groups of " + std::to_string(group) + " " +
        std::to_string(sizeof(T)) + "-byte values, got " + std::to_string(bytes.size()) + " bytes");
  std::vector<T> values(bytes.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

std::vector<LogRow> logOf(const json& j) {
  const std::vector<double> values = valuesOf<double>(j, kLogFields.size(), "log");
  std::vector<LogRow> log(values.size() / kLogFields.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    for (std::size_t k = 0; k < kLogFields.size(); ++k) {
      const double v = values[i * kLogFields.size() + k];
      if (mustBeFinite(k) && !std::isfinite(v))
        bad("log[" + std::to_string(i) + "]." + kLogFields[k].name + ": expected a finite number");
      log[i].*kLogFields[k].member = v;
    }
  }
  return log;
}

ReferencePath referenceOf(const json& j) {
  requireObject(j, "reference");
  ReferencePath r;
  r.length = anyReal(field(j, "length"), "reference.length");
  r.length_to_goal = anyReal(field(j, "length_to_goal"), "reference.length_to_goal");
  r.failure = text(field(j, "failure"), "reference.failure");
  const std::vector<double> xy = valuesOf<double>(field(j, "points"), 2, "reference.points");
  if (!std::all_of(xy.begin(), xy.end(), [](double v) { return std::isfinite(v); }))
    bad("reference.points[]: expected finite numbers");
  for (std::size_t i = 0; i < xy.size(); i += 2) r.points.push_back({xy[i], xy[i + 1]});
  return r;
}

std::map<std::string, std::string> textMap(const json& j, const std::string& what) {
  requireObject(j, what);
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : j.items()) out[k] = text(v, what + "." + k);
  return out;
}

void readIdentity(const json& j, EpisodeRecord& r) {
  const json& k = field(j, "key");
  requireObject(k, "key");
  r.key = {text(field(k, "planner_id"), "key.planner_id"),
           text(field(k, "config_id"), "key.config_id"),
           text(field(k, "setup_id"), "key.setup_id"),
           text(field(k, "scenario"), "key.scenario"),
           text(field(k, "test"), "key.test"),
           static_cast<std::uint64_t>(integer(field(k, "seed"), 0, kMaxSeed, "key.seed"))};
  r.suite = text(field(j, "suite"), "suite");
  r.planner_version = text(field(j, "planner_version"), "planner_version");
  for (const json& f : array(field(j, "planner_features"), "planner_features"))
    r.planner_features.push_back(text(f, "planner_features[]"));
  r.params = textMap(field(j, "params"), "params");
  r.preset = text(field(j, "preset"), "preset");
  r.setup_json = text(field(j, "setup_json"), "setup_json");
  r.scenario_file = text(field(j, "scenario_file"), "scenario_file");
  r.family = text(field(j, "family"), "family");
  r.started = text(field(j, "started"), "started");
  r.finished = text(field(j, "finished"), "finished");
}

// Per-call statistics: one row of stat_names.size() values per log row, or none at all.
void readStats(const json& j, EpisodeResult& res) {
  for (const json& n : array(field(j, "stat_names"), "stat_names"))
    res.stat_names.push_back(text(n, "stat_names[]"));
  const std::size_t width = std::max<std::size_t>(res.stat_names.size(), 1);
  const std::vector<double> stats = valuesOf<double>(field(j, "stats"), width, "stats");
  const std::size_t rows = res.stat_names.empty() ? 0 : res.log.size();
  if (stats.size() != rows * res.stat_names.size())
    bad("stats: expected " + std::to_string(rows) + " rows (one per call), found " +
        std::to_string(stats.size() / width));
  for (std::size_t i = 0; i < rows; ++i) {
    const auto row = stats.begin() + static_cast<std::ptrdiff_t>(i * width);
    res.stats.emplace_back(row, row + static_cast<std::ptrdiff_t>(width));
  }
  const std::vector<std::int32_t> status =
      valuesOf<std::int32_t>(field(j, "call_status"), 1, "call_status");
  if (status.size() != res.log.size())
    bad("call_status: expected one status per call (" + std::to_string(res.log.size()) + ")");
  for (const std::int32_t s : status) {
    if (s < -1000 || s > 1000) bad("call_status[]: expected a whole number from -1000 to 1000");
    res.call_status.push_back(s);
  }
}

void readEvents(const json& j, EpisodeResult& res) {
  for (const json& c : array(field(j, "collisions"), "collisions")) {
    tuple(c, 5, "collisions[]");
    const auto kind = integer(c[1], 0, 1, "collisions[].kind");
    res.collisions.push_back(
        {finite(c[0], "collisions[].time"),
         kind == 0 ? CollisionEvent::Kind::kStatic : CollisionEvent::Kind::kPedestrian,
         static_cast<int>(integer(c[2], -1, std::numeric_limits<int>::max(), "collisions[].id")),
         {finite(c[3], "collisions[].x"), finite(c[4], "collisions[].y")}});
  }
  for (const json& e : array(field(j, "recoveries"), "recoveries")) {
    tuple(e, 2, "recoveries[]");
    res.recoveries.push_back(
        {finite(e[0], "recoveries[].time"), recoveryFromName(text(e[1], "recoveries[].recovery"))});
  }
}

void readResult(const json& j, EpisodeResult& res) {
  res.outcome = outcomeFromName(text(field(j, "outcome"), "outcome"));
  res.detail = text(field(j, "detail"), "detail");
  res.log = logOf(field(j, "log"));
  readStats(j, res);
  res.shortest_path_length = anyReal(field(j, "shortest_path_length"), "shortest_path_length");
  res.reference = referenceOf(field(j, "reference"));
  res.time_limit = anyReal(field(j, "time_limit"), "time_limit");
  res.no_command_calls = count(field(j, "no_command_calls"), "no_command_calls");
  res.limit_violations = count(field(j, "limit_violations"), "limit_violations");
  res.skipped_periods = count(field(j, "skipped_periods"), "skipped_periods");
  readEvents(j, res);
  res.wall_time = anyReal(field(j, "wall_time"), "wall_time");
}

}  // namespace

std::string encodeRecord(const EpisodeRecord& r) {
  const EpisodeResult& res = r.result;
  std::vector<double> stats;
  for (const auto& s : res.stats) stats.insert(stats.end(), s.begin(), s.end());
  const std::vector<std::int32_t> status(res.call_status.begin(), res.call_status.end());
  json collisions = json::array();
  for (const CollisionEvent& c : res.collisions)
    collisions.push_back({c.time, c.kind == CollisionEvent::Kind::kStatic ? 0 : 1, c.pedestrian,
                          c.point.x, c.point.y});
  json recoveries = json::array();
  for (const auto& e : res.recoveries)
    recoveries.push_back({e.time, std::string(recoveryName(e.recovery))});
  json j = {{"key", keyJson(r.key)},
            {"suite", r.suite},
            {"planner_version", r.planner_version},
            {"planner_features", r.planner_features},
            {"params", r.params},
            {"preset", r.preset},
            {"setup_json", r.setup_json},
            {"scenario_file", r.scenario_file},
            {"family", r.family},
            {"started", r.started},
            {"finished", r.finished},
            {"outcome", std::string(outcomeName(res.outcome))},
            {"detail", res.detail},
            {"log", logBinary(res.log)},
            {"stat_names", res.stat_names},
            {"stats", binaryOf(stats)},
            {"call_status", binaryOf(status)},
            {"shortest_path_length", res.shortest_path_length},
            {"reference", referenceJson(res.reference)},
            {"time_limit", res.time_limit},
            {"no_command_calls", res.no_command_calls},
            {"limit_violations", res.limit_violations},
            {"skipped_periods", res.skipped_periods},
            {"collisions", collisions},
            {"recoveries", recoveries},
            {"wall_time", res.wall_time},
            {"max_speed", r.max_speed}};
  const std::vector<std::uint8_t> bytes = json::to_msgpack(j);
  return {bytes.begin(), bytes.end()};
}

EpisodeRecord decodeRecord(std::string_view text, const MetricsDef& metrics_def) {
  if (text.size() > kMaxRecordBytes)
    throw Error("worker result: malformed record: " + std::to_string(text.size()) +
                " bytes, more than the limit of " + std::to_string(kMaxRecordBytes));
  try {
    const json j = json::from_msgpack(text.begin(), text.end());
    requireObject(j, "the record");
    EpisodeRecord r;
    readIdentity(j, r);
    readResult(j, r.result);
    r.max_speed = positive(field(j, "max_speed"), "max_speed");
    MetricsDef md = metrics_def;
    md.shortest_path_length = r.result.shortest_path_length;
    md.max_speed = r.max_speed;
    r.result.metrics = computeMetrics(r.result.log, md, r.result.outcome == Outcome::kSuccess);
    return r;
  } catch (const json::exception& e) {
    throw Error(std::string("worker result: malformed record: ") + e.what());
  } catch (const Error& e) {
    throw Error(std::string("worker result: malformed record: ") + e.what());
  }
}

}  // namespace mrpb
