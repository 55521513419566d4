#include "mrpb/record_codec.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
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
// infinities and NaN included), and a worker's record is written and read about 3 x faster,
// which the parent of a one-job suite otherwise waits for between episodes.
json rowJson(const LogRow& r) {
  json a = json::array();
  for (const LogField& f : kLogFields) a.push_back(r.*f.member);
  return a;
}

json referenceJson(const ReferencePath& r) {
  json points = json::array();
  for (const Vec2& p : r.points) points.push_back({p.x, p.y});
  return {{"length", r.length},
          {"length_to_goal", r.length_to_goal},
          {"failure", r.failure},
          {"points", points}};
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

std::vector<double> reals(const json& j, const std::string& what) {
  std::vector<double> v;
  for (const json& x : array(j, what)) v.push_back(anyReal(x, what));
  return v;
}

// Which log fields must be finite: time, pose, velocity and compute time always are; the
// clearances and distances may be infinite (nothing near) or NaN (not measured).
bool mustBeFinite(std::size_t field_index) { return field_index <= 7; }

// The names are made only for an error: a record has thousands of rows.
LogRow rowOf(const json& j, std::size_t i) {
  const auto what = [i] { return "log[" + std::to_string(i) + "]"; };
  if (!j.is_array() || j.size() != kLogFields.size()) tuple(j, kLogFields.size(), what());
  LogRow r;
  for (std::size_t k = 0; k < kLogFields.size(); ++k) {
    const json& v = j[k];
    const auto name = [&] { return what() + "." + kLogFields[k].name; };
    if (!v.is_number()) bad(name() + ": expected a number");
    const double x = v.get<double>();
    if (mustBeFinite(k) && !std::isfinite(x)) bad(name() + ": expected a finite number");
    r.*kLogFields[k].member = x;
  }
  return r;
}

ReferencePath referenceOf(const json& j) {
  requireObject(j, "reference");
  ReferencePath r;
  r.length = anyReal(field(j, "length"), "reference.length");
  r.length_to_goal = anyReal(field(j, "length_to_goal"), "reference.length_to_goal");
  r.failure = text(field(j, "failure"), "reference.failure");
  for (const json& p : array(field(j, "points"), "reference.points")) {
    tuple(p, 2, "reference.points[]");
    r.points.push_back({finite(p[0], "reference.points[]"), finite(p[1], "reference.points[]")});
  }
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
  const json& stats = array(field(j, "stats"), "stats");
  const std::size_t rows = res.stat_names.empty() ? 0 : res.log.size();
  if (stats.size() != rows)
    bad("stats: expected " + std::to_string(rows) + " rows (one per call), found " +
        std::to_string(stats.size()));
  for (const json& row : stats) {
    res.stats.push_back(reals(tuple(row, res.stat_names.size(), "stats[]"), "stats[]"));
  }
  for (const json& s : array(field(j, "call_status"), "call_status"))
    res.call_status.push_back(static_cast<int>(integer(s, -1000, 1000, "call_status[]")));
  if (res.call_status.size() != res.log.size())
    bad("call_status: expected one status per call (" + std::to_string(res.log.size()) + ")");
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
  const json& log = array(field(j, "log"), "log");
  for (std::size_t i = 0; i < log.size(); ++i) res.log.push_back(rowOf(log[i], i));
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
  json log = json::array();
  for (const LogRow& row : res.log) log.push_back(rowJson(row));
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
            {"log", log},
            {"stat_names", res.stat_names},
            {"stats", res.stats},
            {"call_status", res.call_status},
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
