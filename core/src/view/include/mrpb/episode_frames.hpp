// Frames: what `mrpb view` shows of an episode, one frame per plan() call: the scan, the local
// costmap window, the pruned global plan, the pedestrians and the planner's own geometry, with
// the maps, the log and the collisions around them. Positions are quantised to centimetres,
// angles to milliradians; the format is in docs/viewer.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/planner_geometry.hpp"
#include "mrpb/sandbox.hpp"

namespace mrpb {

// A map as the viewer draws it: 0 free, 1 occupied, 2 unknown per cell.
struct FrameMap {
  GridInfo info;
  std::vector<std::uint8_t> cells;
};

struct FramePedestrian {
  double x, y, vx, vy, radius;
};

struct Frame {
  double t = 0.0;
  mrpb_pose2 pose{};  // what the planner was told (with noise: the belief)
  LaserScan scan;
  CostGrid costmap;  // the local window
  std::vector<mrpb_point2> plan;
  std::vector<FramePedestrian> pedestrians;
  std::vector<GeometryItem> geometry;
  double command_v = 0.0, command_omega = 0.0;
  int status = 0;
};

struct EpisodeFrames {
  std::string planner, scenario, test, outcome, detail;
  double robot_radius = 0.0, footprint_radius = 0.0;
  mrpb_pose2 start{}, goal{};
  FrameMap truth, prior;
  std::vector<Frame> frames;
  std::vector<LogRow> log;  // one row per frame: the true pose, v, omega, d, c
  std::vector<CollisionEvent> collisions;
  bool geometry_offered = false;  // the planner has MRPB_EXT_DEBUG_GEOMETRY
};

// The viewer's class of an occupancy value: unknown (< 0), occupied (>= 65, map_server's
// occupied_thresh), free.
FrameMap frameMapOf(const OccupancyGrid& grid);

// Collects frames through EpisodeHooks::on_call; enables the planner's geometry when offered.
class FrameRecorder {
 public:
  FrameRecorder(const EpisodeDef& def, PlannerInstance& planner);
  void add(const CallView& call);
  // The log, the collisions and the outcome, from the finished episode.
  EpisodeFrames finish(const EpisodeResult& result, std::string planner, std::string scenario,
                       std::string test);

 private:
  PlannerInstance& planner_;
  EpisodeFrames frames_;
};

// The frames as bytes: "MRPBFRM1" then zlib-compressed records (docs/viewer.md). Quantised:
// decode(encode(f)) equals f up to 1 cm, 1 mrad, 1 mm/s and float ranges.
std::string encodeFrames(const EpisodeFrames& frames);
// Throws mrpb::Error naming `what` (a file) and the field, for bytes that are not frames.
EpisodeFrames decodeFrames(std::string_view bytes, const std::string& what);

// Runs the episode as runEpisode does; with `keep`, records its frames and returns them encoded
// (else ""). The trajectory is the same either way.
std::string runEpisodeWithFrames(const EpisodeDef& def, PlannerInstance& planner,
                                 EpisodeHooks hooks, bool keep, EpisodeResult& result,
                                 const std::string& planner_id, const std::string& scenario,
                                 const std::string& test);

// From a worker to its parent: encoded frames as one tagged report-pipe frame, sent when they
// take at most half of the report limit (else a note on stderr, the worker's log: the episode's
// result must not be lost to its frames).
void sendFrames(SandboxChannel& channel, const std::string& encoded, std::size_t max_report);
// The encoded frames among what a worker sent, "" when it sent none.
std::string framesSent(const SandboxOutcome& out);

// The file name of frames in a run folder.
inline constexpr const char* kFramesFile = "frames.bin";

// Writes encoded frames to dir/frames.bin atomically (throws mrpb::Error naming the file).
void writeFramesFile(const std::filesystem::path& dir, std::string_view encoded);
// Reads and decodes a frames file; throws mrpb::Error naming it when it is missing or corrupt.
EpisodeFrames readFramesFile(const std::filesystem::path& file);

}  // namespace mrpb
