// plan() of every planner the build's plugin folder offers, on observations recorded from MRPB
// episodes: the replay of `mrpb bench` (mrpb/planner_bench.hpp), with the planners' defaults
// and the recordings of observation_recordings.hpp. One iteration is one pass over a
// recording; the counters give the calls' mean, median, p95, p99 and max (ms). Each planner
// replays its own episode on each MRPB scene, so its state (TEB's band, an OMPL path) evolves
// as in closed loop; replaying another planner's poses would leave TEB's band behind the
// robot. Files in MRPB_OBSERVATIONS are replayed by every planner (open loop).
#include <benchmark/benchmark.h>

#include <exception>
#include <memory>
#include <string>

#include "bench_registration.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_bench.hpp"
#include "mrpb_scenes.hpp"
#include "observation_recordings.hpp"

namespace {

constexpr std::uint64_t kSeed = 1;

void registerRecording(const std::shared_ptr<mrpb::PlannerType>& type,
                       const mrpb::bench::Recording& recording) {
  const std::string name = "PlannerCall/" + type->id() + "/" + recording.name;
  if (!mrpb::selectedByFilter(name)) return;
  std::shared_ptr<const mrpb::ObservationLog> log;
  try {
    log = std::make_shared<const mrpb::ObservationLog>(mrpb::bench::loadRecording(recording));
  } catch (const std::exception& e) {
    mrpb::bench::registerSkipped(name, e.what());
    return;
  }
  mrpb::registerReplay(
      name,
      [type](const mrpb_robot& robot) {
        return std::make_unique<mrpb::PlannerInstance>(type, robot);
      },
      log, kSeed);
}

void registerPlannerCalls() {
  if (mrpb::bench::buildPlugins().planners().empty()) {
    mrpb::bench::registerSkipped("PlannerCall", "no planner plugins in " MRPB_PLUGIN_BUILD_DIR);
    return;
  }
  for (const auto& type : mrpb::bench::buildPlugins().planners())
    for (const auto& recording : mrpb::bench::recordings(type->id()))
      registerRecording(type, recording);
}

[[maybe_unused]] const bool kRegistered = mrpb::bench::registerAtStartup(registerPlannerCalls);

}  // namespace
