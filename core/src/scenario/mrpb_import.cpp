// The MRPB 1.0 data repository's layout -> scenario files (mapping: docs/scenarios.md,
// "MRPB 1.0 import").
#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "gazebo_world.hpp"
#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;

struct MrpbEntry {
  const char* name;
  ScenarioFamily family;
  const char* truth;  // maps/<truth>; nullptr: generated open space
  const char* prior;  // map10cm/<prior>; nullptr: the truth
  const char* world;  // worlds/<world>.world
  const char* description;
};

// The paper's scenarios (a)-(h), the partially unknown and the dynamic ones.
constexpr MrpbEntry kEntries[] = {
    {"office02", ScenarioFamily::kStatic, "office02", "office02", "office02",
     "MRPB (a): indoor office, 29.4 x 21.9 m"},
    {"shopping_mall", ScenarioFamily::kStatic, "shopping_mall", "shopping_mall", "shopping_mall",
     "MRPB (b): shopping mall, 35.2 x 35.3 m"},
    {"maze", ScenarioFamily::kStatic, "maze", "maze", "maze", "MRPB (c): maze, 23.7 x 25.5 m"},
    {"room02", ScenarioFamily::kStatic, "room02", "room02", "room02",
     "MRPB (d): family house with dense obstacles"},
    {"office01add", ScenarioFamily::kStatic, "office01add", "office01add", "office01add",
     "MRPB (e): family house with dense obstacles (table legs, furniture)"},
    {"narrow_graph", ScenarioFamily::kStatic, "narrow_graph", "narrow_graph", "narrow_graph",
     "MRPB (f): narrow passage with continuous U-turns"},
    {"track", ScenarioFamily::kStatic, "track", "track", "track",
     "MRPB (g): narrow passage with an acute (~135 deg) turn"},
    {"office02_partially_unknown", ScenarioFamily::kPartiallyUnknown, "office02",
     "office02_partially_unknown", "office02",
     "MRPB partially unknown (a): office02 with a 13.0 x 7.7 m unknown rectangle in the prior"},
    {"shopping_mall_partially_unknown", ScenarioFamily::kPartiallyUnknown, "shopping_mall",
     "shopping_mall_partially_unknown", "shopping_mall",
     "MRPB partially unknown (b): shopping mall with an unknown rectangle in the prior"},
    {"office02_dynamic", ScenarioFamily::kDynamic, "office02", "office02", "office02_dynamic",
     "MRPB dynamic (a): office02 with 2 walking people"},
    {"shopping_mall_dynamic", ScenarioFamily::kDynamic, "shopping_mall", "shopping_mall",
     "shopping_mall_dynamic", "MRPB dynamic (b): shopping mall, 2 people in the T corridor"},
    {"six_people", ScenarioFamily::kDynamic, nullptr, nullptr, "six_people",
     "MRPB (h): open space crossed by 6 walking people"},
};

// The area six_people's people and robot use (README), and the free margin around it.
constexpr double kOpenSpaceArea[4] = {-4.0, -5.0, 4.0, 10.0};
constexpr double kOpenSpaceMargin = 2.0;
constexpr double kOpenSpaceResolution = 0.05;

fs::path requireFile(const fs::path& p) {
  if (const auto problem = limits::regularFileProblem(p))
    throw Error(p.string() + ": expected this MRPB file (" + *problem + ")");
  return p;
}

// config.txt: "# Test N" blocks of ROS launch <arg name="initial_pose_x" default="..."/> lines.
std::vector<ScenarioTest> readConfig(const fs::path& file) {
  std::ifstream in(requireFile(file));
  static const std::regex kArg(R"re(<arg\s+name\s*=\s*"(\w+)"\s+default\s*=\s*"([^"]*)"\s*/>)re");
  static const std::regex kTest(R"(#\s*Test\s*(\d+))");
  std::vector<std::map<std::string, double>> blocks;
  std::vector<int> block_lines;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::smatch m;
    if (std::regex_search(line, m, kTest)) {
      blocks.emplace_back();
      block_lines.push_back(line_no);
    } else if (std::regex_search(line, m, kArg)) {
      if (blocks.empty())
        throw Error(file.string() + ":" + std::to_string(line_no) +
                    ": expected a '# Test N' line before the first <arg>");
      try {
        std::size_t used = 0;
        blocks.back()[m[1]] = std::stod(m[2], &used);
        if (used != static_cast<std::size_t>(m[2].length()))
          throw std::invalid_argument("trailing text");
      } catch (const std::exception&) {
        throw Error(file.string() + ":" + std::to_string(line_no) + ": " + std::string(m[1]) +
                    ": expected a number, got '" + std::string(m[2]) + "'");
      }
    }
  }
  std::vector<ScenarioTest> tests;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    auto get = [&](const char* key) {
      auto it = blocks[i].find(key);
      if (it == blocks[i].end()) {
        throw Error(file.string() + ":" + std::to_string(block_lines[i]) +
                    ": test block lacks <arg name=\"" + key + "\">");
      }
      return it->second;
    };
    const std::string where = file.string() + ":" + std::to_string(block_lines[i]) + ": test ";
    tests.push_back(
        {"test" + std::to_string(i + 1),
         limits::checkedPose({get("initial_pose_x"), get("initial_pose_y"), get("initial_pose_a")},
                             where + "start"),
         limits::checkedPose({get("goal_pose_x"), get("goal_pose_y"), get("goal_pose_a")},
                             where + "goal"),
         std::nullopt, std::nullopt});
  }
  if (tests.empty()) throw Error(file.string() + ": expected at least one '# Test N' block");
  return tests;
}

// An all-free map covering the open-space area, the pedestrians and the tests, with a margin.
fs::path writeOpenSpace(const fs::path& out_dir, const std::vector<Pedestrian>& peds,
                        const std::vector<ScenarioTest>& tests) {
  double x0 = kOpenSpaceArea[0], y0 = kOpenSpaceArea[1], x1 = kOpenSpaceArea[2],
         y1 = kOpenSpaceArea[3];
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const Pedestrian& p : peds) {
    for (const PedestrianWaypoint& w : p.waypoints) grow(w.position.x, w.position.y);
  }
  for (const ScenarioTest& t : tests) grow(t.start.x, t.start.y), grow(t.goal.x, t.goal.y);
  GridInfo info;
  info.resolution = kOpenSpaceResolution;
  info.origin_x = std::floor(x0 - kOpenSpaceMargin);
  info.origin_y = std::floor(y0 - kOpenSpaceMargin);
  const double width = std::ceil((x1 + kOpenSpaceMargin - info.origin_x) / info.resolution);
  const double height = std::ceil((y1 + kOpenSpaceMargin - info.origin_y) / info.resolution);
  limits::checkGridShape(width, height, info.resolution, info.origin_x, info.origin_y,
                         "six_people: the open space around its people and tests");
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  fs::create_directories(out_dir / "maps");
  const fs::path yaml = out_dir / "maps" / "six_people.yaml";
  saveMap(OccupancyGrid(info, kOccupancyFree), yaml);
  return yaml;
}

// How well the world's shapes agree with the 5 cm map: the share of shape cells the map does not
// contradict, i.e. that are unknown there or have an occupied cell within one cell. The maps
// were drawn by a wavefront from the origin, which marks only the wall surface it reaches and
// leaves the wall's inside and far side unknown: counting only occupied cells would score a
// correctly placed 15 cm wall at about one half (track's walls did). A shape misplaced by the
// pose chain lands on floor the map has as free.
double agreement(const scenario::GazeboWorld& world, const OccupancyGrid& map) {
  OccupancyGrid shapes(map.info, kOccupancyFree);
  scenario::rasterize(world, shapes);
  auto value = [&](int x, int y) {
    return map.info.contains(x, y) ? map.at(x, y) : kOccupancyFree;
  };
  long total = 0, matched = 0;
  for (int y = 0; y < shapes.info.height; ++y) {
    for (int x = 0; x < shapes.info.width; ++x) {
      if (shapes.at(x, y) != kOccupancyOccupied) continue;
      ++total;
      bool hit = value(x, y) == kOccupancyUnknown;
      for (int dy = -1; dy <= 1 && !hit; ++dy) {
        for (int dx = -1; dx <= 1 && !hit; ++dx) hit = value(x + dx, y + dy) == kOccupancyOccupied;
      }
      matched += hit ? 1 : 0;
    }
  }
  return total == 0 ? 1.0 : static_cast<double>(matched) / static_cast<double>(total);
}

std::string worldReport(const scenario::GazeboWorld& w, const fs::path& file,
                        const std::optional<OccupancyGrid>& truth, const MrpbImportDef& def) {
  std::ostringstream s;
  s << "  world " << file.filename().string() << ": " << w.rectangles.size() << " boxes and "
    << w.discs.size() << " cylinders cut at " << def.laser_height << " m, " << w.shapes_off_plane
    << " shapes above/below that plane, " << w.actors.size() << " actors";
  if (truth)
    s << "; " << std::lround(100.0 * agreement(w, *truth))
      << "% of their cells agree with the 5 cm map (occupied within a cell, or unknown)";
  s << (def.world_geometry ? " (added to the truth)" : " (not used: the 5 cm map is the truth)");
  for (const std::string& m : w.meshes) s << "\n  mesh not used as geometry: " << m;
  for (const std::string& u : w.unsupported) s << "\n  shape not used: " << u;
  for (const std::string& warn : w.warnings) s << "\n  warning: " << warn;
  return s.str();
}

Scenario describe(const MrpbEntry& e, const fs::path& dir, const fs::path& out_dir,
                  const MrpbImportDef& def, std::vector<std::string>& log) {
  Scenario s;
  s.name = e.name;
  s.family = e.family;
  s.description = e.description;
  s.tests = readConfig(dir / "map10cm" / e.name / "config.txt");
  const fs::path world_file = requireFile(dir / "worlds" / (std::string(e.world) + ".world"));
  const scenario::GazeboWorld world =
      scenario::readGazeboWorld(world_file, def.laser_height, def.pedestrian_radius);
  if (e.family == ScenarioFamily::kDynamic) s.pedestrians = world.actors;
  std::optional<OccupancyGrid> truth;
  if (e.truth != nullptr) {
    s.sources.truth_map = requireFile(dir / "maps" / e.truth / "map.yaml");
    truth = loadMap(s.sources.truth_map);
  } else {
    s.sources.truth_map = writeOpenSpace(out_dir, s.pedestrians, s.tests);
  }
  if (e.prior != nullptr) s.sources.prior_map = requireFile(dir / "map10cm" / e.prior / "map.yaml");
  if (def.world_geometry) {
    s.sources.truth_world = world_file;
    s.sources.laser_height = def.laser_height;
  }
  log.push_back(s.name + ": " + std::to_string(s.tests.size()) + " tests, " +
                std::to_string(s.pedestrians.size()) + " pedestrians (disc radius " +
                std::to_string(def.pedestrian_radius).substr(0, 4) + " m)");
  log.push_back(worldReport(world, world_file, truth, def));
  return s;
}

// Each scenario is written to a temporary file beside its target and loaded back (every start
// and goal free in the truth, every path resolvable); only when all of them load are they
// renamed into place. A failure leaves no scenario file of this run behind.
void writeAllOrNone(const std::vector<Scenario>& scenarios, const std::vector<fs::path>& files) {
  std::vector<fs::path> temps;
  for (const fs::path& f : files)
    temps.push_back(f.parent_path() / ("." + f.filename().string() + ".tmp"));
  try {
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      saveScenario(scenarios[i], temps[i]);
      loadScenario(temps[i]);
    }
    for (std::size_t i = 0; i < scenarios.size(); ++i) fs::rename(temps[i], files[i]);
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& t : temps) fs::remove(t, ignored);
    throw;
  }
}

}  // namespace

MrpbImportResult importMrpb(const fs::path& mrpb_dir, const fs::path& out_dir,
                            const MrpbImportDef& def) {
  for (const char* sub : {"maps", "map10cm", "worlds"}) {
    if (!fs::is_directory(mrpb_dir / sub)) {
      throw Error(mrpb_dir.string() + ": expected an MRPB repository layout with " + sub + "/");
    }
  }
  if (!(def.pedestrian_radius > 0.0 && def.pedestrian_radius <= 10.0))
    throw Error("--pedestrian-radius: expected a radius in (0, 10] m");
  limits::checkedCoordinate(def.laser_height, "--laser-height");
  fs::create_directories(out_dir);
  MrpbImportResult result;
  // Every input is read before anything is written, so malformed data writes nothing.
  std::vector<Scenario> scenarios;
  for (const MrpbEntry& e : kEntries)
    scenarios.push_back(
        describe(e, fs::absolute(mrpb_dir), fs::absolute(out_dir), def, result.log));
  for (const Scenario& s : scenarios) result.scenario_files.push_back(out_dir / (s.name + ".yaml"));
  writeAllOrNone(scenarios, result.scenario_files);
  return result;
}

}  // namespace mrpb
