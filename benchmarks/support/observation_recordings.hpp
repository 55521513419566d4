// The observation sets the per-call benchmarks replay: the files MRPB_OBSERVATIONS names (made
// with `mrpb record`), else a planner's own episodes on MRPB scenes, recorded into the build tree
// the first time they are needed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mrpb/observation_log.hpp"
#include "mrpb_scenes.hpp"

namespace mrpb::bench {

struct Recording {
  std::string name;               // for benchmark names: the scene, or the file's stem
  std::filesystem::path file;     // the observation log
  std::optional<SceneRef> scene;  // set when the file is ours to record if missing
  std::string recorder;           // the planner that records it
};

// The planner that records a scene when no other is named (MRPB's own baseline, at its defaults).
inline constexpr const char* kRecordingPlanner = "dwa";

// MRPB_OBSERVATIONS (colon-separated files, or folders of *.obs files) when set, whoever
// replays them; otherwise defaultScenes() as `recorder` drove them, cached under
// cacheDir()/observations.
std::vector<Recording> recordings(const std::string& recorder = kRecordingPlanner);

// One MRPB scene as `recorder` drove it, cached under cacheDir()/observations.
Recording sceneRecording(const SceneRef& scene, const std::string& recorder = kRecordingPlanner);

// Loads the recording, running and saving its episode first when the file is missing.
// Throws mrpb::Error when it cannot (no file and no scene, no MRPB data, no such plugin).
ObservationLog loadRecording(const Recording& recording);

}  // namespace mrpb::bench
