#include "mrpb/record_codec.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

using nlohmann::json;

// JSON has no infinities; person_d and ttc are often infinite, so non-finite values travel as
// strings. Finite doubles round-trip exactly (nlohmann prints 17 significant digits).
json real(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

double real(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

json rowJson(const LogRow& r) {
  json a = json::array();
  for (const LogField& f : kLogFields) a.push_back(real(r.*f.member));
  return a;
}

LogRow rowOf(const json& j) {
  LogRow r;
  for (std::size_t i = 0; i < kLogFields.size(); ++i) r.*kLogFields[i].member = real(j.at(i));
  return r;
}

json referenceJson(const ReferencePath& r) {
  json points = json::array();
  for (const Vec2& p : r.points) points.push_back({p.x, p.y});
  return {{"length", real(r.length)},
          {"length_to_goal", real(r.length_to_goal)},
          {"failure", r.failure},
          {"points", points}};
}

ReferencePath referenceOf(const json& j) {
  ReferencePath r;
  r.length = real(j.at("length"));
  r.length_to_goal = real(j.at("length_to_goal"));
  r.failure = j.at("failure");
  for (const json& p : j.at("points")) r.points.push_back({p.at(0), p.at(1)});
  return r;
}

json keyJson(const EpisodeKey& k) {
  return {{"planner_id", k.planner_id}, {"config_id", k.config_id}, {"setup_id", k.setup_id},
          {"scenario", k.scenario},     {"test", k.test},           {"seed", k.seed}};
}

}  // namespace

std::string encodeRecord(const EpisodeRecord& r) {
  const EpisodeResult& res = r.result;
  json log = json::array();
  for (const LogRow& row : res.log) log.push_back(rowJson(row));
  json stats = json::array();
  for (const auto& s : res.stats) {
    json a = json::array();
    for (double v : s) a.push_back(real(v));
    stats.push_back(a);
  }
  json collisions = json::array();
  for (const CollisionEvent& c : res.collisions)
    collisions.push_back({real(c.time), c.kind == CollisionEvent::Kind::kStatic ? 0 : 1,
                          c.pedestrian, real(c.point.x), real(c.point.y)});
  json recoveries = json::array();
  for (const auto& e : res.recoveries)
    recoveries.push_back({real(e.time), std::string(recoveryName(e.recovery))});
  json j = {{"key", keyJson(r.key)},
            {"suite", r.suite},
            {"planner_version", r.planner_version},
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
            {"stats", stats},
            {"call_status", res.call_status},
            {"shortest_path_length", real(res.shortest_path_length)},
            {"reference", referenceJson(res.reference)},
            {"time_limit", real(res.time_limit)},
            {"no_command_calls", res.no_command_calls},
            {"limit_violations", res.limit_violations},
            {"collisions", collisions},
            {"recoveries", recoveries},
            {"wall_time", real(res.wall_time)},
            {"max_speed", r.max_speed}};
  return j.dump();
}

EpisodeRecord decodeRecord(std::string_view text, const MetricsDef& metrics_def) {
  try {
    const json j = json::parse(text);
    EpisodeRecord r;
    const json& k = j.at("key");
    r.key = {k.at("planner_id"), k.at("config_id"), k.at("setup_id"),
             k.at("scenario"),   k.at("test"),      k.at("seed")};
    r.suite = j.at("suite");
    r.planner_version = j.at("planner_version");
    r.params = j.at("params").get<std::map<std::string, std::string>>();
    r.preset = j.at("preset");
    r.setup_json = j.at("setup_json");
    r.scenario_file = j.at("scenario_file");
    r.family = j.at("family");
    r.started = j.at("started");
    r.finished = j.at("finished");
    EpisodeResult& res = r.result;
    res.outcome = outcomeFromName(j.at("outcome").get<std::string>());
    res.detail = j.at("detail");
    for (const json& row : j.at("log")) res.log.push_back(rowOf(row));
    res.stat_names = j.at("stat_names").get<std::vector<std::string>>();
    for (const json& s : j.at("stats")) {
      std::vector<double> v;
      for (const json& x : s) v.push_back(real(x));
      res.stats.push_back(std::move(v));
    }
    res.call_status = j.at("call_status").get<std::vector<int>>();
    res.shortest_path_length = real(j.at("shortest_path_length"));
    res.reference = referenceOf(j.at("reference"));
    res.time_limit = real(j.at("time_limit"));
    res.no_command_calls = j.at("no_command_calls");
    res.limit_violations = j.at("limit_violations");
    for (const json& c : j.at("collisions"))
      res.collisions.push_back({real(c.at(0)),
                                c.at(1).get<int>() == 0 ? CollisionEvent::Kind::kStatic
                                                        : CollisionEvent::Kind::kPedestrian,
                                c.at(2).get<int>(),
                                {real(c.at(3)), real(c.at(4))}});
    for (const json& e : j.at("recoveries"))
      res.recoveries.push_back({real(e.at(0)), recoveryFromName(e.at(1).get<std::string>())});
    res.wall_time = real(j.at("wall_time"));
    MetricsDef md = metrics_def;
    md.shortest_path_length = res.shortest_path_length;
    md.max_speed = j.at("max_speed");
    res.metrics = computeMetrics(res.log, md, res.outcome == Outcome::kSuccess);
    return r;
  } catch (const json::exception& e) {
    throw Error(std::string("worker result: malformed record: ") + e.what());
  }
}

}  // namespace mrpb
