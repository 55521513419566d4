// The observation sets the per-call benchmarks replay: the files MRPB_OBSERVATIONS names (made
// with `mrpb record`), else DWA's episodes on MRPB scenes, recorded into the build tree the first
// time they are needed.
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
};

// MRPB_OBSERVATIONS (colon-separated files, or folders of *.obs files) when set; otherwise
// defaultScenes(), cached under cacheDir()/observations.
std::vector<Recording> recordings();

// The DWA recording of one MRPB scene, cached under cacheDir()/observations.
Recording sceneRecording(const SceneRef& scene);

// Loads the recording, running and saving its DWA episode first when the file is missing.
// Throws mrpb::Error when it cannot (no file and no scene, no MRPB data, no dwa plugin).
ObservationLog loadRecording(const Recording& recording);

// The planner that records the default scenes (MRPB's own baseline, at its defaults).
inline constexpr const char* kRecordingPlanner = "dwa";

}  // namespace mrpb::bench
