// One TEB plan() per iteration with MRPB's settings (4 outer x 5 inner rounds) on a realistic
// observation: the 110 x 110 local costmap (0.05 m) of a curved corridor with a box, a 3.9 m
// curved global plan, and a robot already moving. The band is warm from earlier calls, as in an
// episode; each iteration restores that warm band so every call solves the same problem.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bench_registration.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_bench.hpp"
#include "mrpb/teb/band_ldlt.hpp"
#include "mrpb/teb/corridor_scene.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/obstacles.hpp"
#include "mrpb/teb/problem.hpp"
#include "mrpb/teb/teb_planner.hpp"
#include "observation_recordings.hpp"

namespace {

using mrpb::teb::testing::CorridorScene;

template <class SolverT>
void runPlan(benchmark::State& state, bool pedestrian) {
  CorridorScene scene(pedestrian);
  scene.setRobot(CorridorScene::arcPose(0.1), {0.4, 0.0, 0.12});
  const mrpb_observation obs = scene.observation();
  const mrpb::teb::TebConfig cfg;  // MRPB defaults
  SolverT solver;
  mrpb::teb::TebPlanner warm(mrpb_robot_default());
  mrpb_command cmd{sizeof(mrpb_command), {}};
  for (int k = 0; k < 3; ++k) warm.plan(cfg, solver, obs, cmd);  // warm start as in an episode
  for (auto _ : state) {
    mrpb::teb::TebPlanner planner = warm;
    planner.plan(cfg, solver, obs, cmd);
    benchmark::DoNotOptimize(cmd);
  }
  const auto stats = warm.stats();
  state.counters["band_size"] = stats[3].value;
  state.counters["obstacles"] = stats[4].value;
  state.counters["obstacle_edges"] = stats[5].value;
  state.counters["iterations"] = stats[1].value;
}

void BM_TebNloptPlan(benchmark::State& state) { runPlan<mrpb::teb::NloptSolver>(state, false); }
void BM_TebIpoptPlan(benchmark::State& state) { runPlan<mrpb::teb::IpoptSolver>(state, false); }
void BM_TebNloptPlanPedestrian(benchmark::State& state) {
  runPlan<mrpb::teb::NloptSolver>(state, true);
}
void BM_TebIpoptPlanPedestrian(benchmark::State& state) {
  runPlan<mrpb::teb::IpoptSolver>(state, true);
}

// The latest global path handed over at or before observation i.
std::span<const mrpb_pose2> pathBefore(const mrpb::ObservationLog& log, std::size_t i) {
  for (std::size_t j = i + 1; j-- > 0;)
    if (!log.newGlobalPath(j).empty()) return log.newGlobalPath(j);
  return {};
}

template <class SolverT>
void runColdCalls(benchmark::State& state, const mrpb::ObservationLog& log) {
  const mrpb::teb::TebConfig cfg;  // MRPB defaults
  SolverT solver;
  mrpb::teb::TebPlanner planner(log.robot());
  std::vector<double> band_sizes;
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::span<const mrpb_pose2> path = pathBefore(log, i);
    planner.reset();
    planner.setGlobalPath(
        {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()), path.data()});
    const mrpb_observation obs = log.observation(i);
    state.ResumeTiming();
    mrpb_command cmd{sizeof(mrpb_command), {}};
    try {
      planner.plan(cfg, solver, obs, cmd);
    } catch (const mrpb::NoCommand&) {
      // a zero command is a call like any other here
    }
    benchmark::DoNotOptimize(cmd);
    band_sizes.push_back(planner.stats()[3].value);
    i = (i + 1) % log.size();
  }
  state.counters["band_p50"] = mrpb::percentile(band_sizes, 0.5);
  state.counters["band_max"] = *std::max_element(band_sizes.begin(), band_sizes.end());
}

// One optimisation round as teb_ipopt meets it halfway through a recorded episode: the band
// after planning every call before, and that call's costmap obstacles.
struct RecordedRound {
  mrpb::teb::TebConfig cfg;  // MRPB defaults
  mrpb::teb::TebPlanner planner;
  std::vector<mrpb::Vec2> obstacles;
  std::unique_ptr<mrpb::teb::Problem> problem;
  std::vector<double> z;

  explicit RecordedRound(const mrpb::ObservationLog& log) : planner(log.robot()) {
    mrpb::teb::IpoptSolver solver;
    const std::size_t middle = log.size() / 2;
    for (std::size_t i = 0; i <= middle; ++i) {
      const std::span<const mrpb_pose2> path = log.newGlobalPath(i);
      if (!path.empty()) {
        planner.setGlobalPath(
            {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()), path.data()});
      }
      mrpb_command cmd{sizeof(mrpb_command), {}};
      try {
        planner.plan(cfg, solver, log.observation(i), cmd);
      } catch (const mrpb::NoCommand&) {
        // the band stays as the planner left it
      }
    }
    const mrpb_observation obs = log.observation(middle);
    obstacles =
        mrpb::teb::costmapObstacles(obs.local_costmap, {obs.pose.x, obs.pose.y, obs.pose.theta},
                                    cfg.costmap_obstacles_behind_robot_dist);
    problem = std::make_unique<mrpb::teb::Problem>(
        cfg, planner.band(), mrpb::teb::ProblemInputs{obstacles, {}, {}, {}, 0}, 1.0);
    z = problem->variables(planner.band());
  }
};

// Problem::evaluate: the value alone (Ipopt's line search) or with the gradient and Gauss-Newton
// Hessian (each accepted point).
void runEvaluate(benchmark::State& state, const RecordedRound& round, bool derivatives) {
  const int n = round.problem->numVariables();
  std::vector<double> grad(n), hessian(n * (mrpb::teb::Problem::kBandwidth + 1));
  for (auto _ : state) {
    benchmark::DoNotOptimize(round.problem->evaluate(round.z.data(),
                                                     derivatives ? grad.data() : nullptr,
                                                     derivatives ? hessian.data() : nullptr));
    benchmark::ClobberMemory();
  }
  state.counters["edges"] = round.problem->edgeCount();
  state.counters["obstacle_edges"] = round.problem->obstacleEdgeCount();
}

// teb_ipopt's linear solver on the damped Gauss-Newton Hessian, as Ipopt hands it over without
// its barrier diagonal (about five factorisations per round).
void runBandFactor(benchmark::State& state, const RecordedRound& round) {
  const int n = round.problem->numVariables(), b = mrpb::teb::Problem::kBandwidth;
  std::vector<double> grad(n), hessian(n * (b + 1));
  round.problem->evaluate(round.z.data(), grad.data(), hessian.data());
  for (int r = 0; r < n; ++r) hessian[r * (b + 1)] += mrpb::teb::IpoptDef{}.damping;
  std::vector<double> band;
  for (auto _ : state) {
    band = hessian;
    benchmark::DoNotOptimize(mrpb::teb::factorBandLdlt(n, b, band.data()));
    benchmark::ClobberMemory();
  }
  state.counters["variables"] = n;
}

void registerRounds() {
  for (const auto& recording : mrpb::bench::recordings("teb_ipopt")) {
    const std::string value = "TebEvaluate/value/" + recording.name;
    const std::string derivatives = "TebEvaluate/derivatives/" + recording.name;
    const std::string factor = "TebBandFactor/" + recording.name;
    if (!mrpb::selectedByFilter(value) && !mrpb::selectedByFilter(derivatives) &&
        !mrpb::selectedByFilter(factor))
      continue;
    std::shared_ptr<const RecordedRound> round;
    try {
      const mrpb::ObservationLog log = mrpb::bench::loadRecording(recording);
      if (log.size() == 0) throw mrpb::Error(recording.file.string() + ": no observations");
      round = std::make_shared<const RecordedRound>(log);
    } catch (const std::exception& e) {
      mrpb::bench::registerSkipped("TebRound/" + recording.name, e.what());
      continue;
    }
    benchmark::RegisterBenchmark(value.c_str(), [round](benchmark::State& s) {
      runEvaluate(s, *round, false);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(derivatives.c_str(), [round](benchmark::State& s) {
      runEvaluate(s, *round, true);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(factor.c_str(), [round](benchmark::State& s) {
      runBandFactor(s, *round);
    })->Unit(benchmark::kMicrosecond);
  }
}

void registerColdCalls() {
  for (const auto& recording : mrpb::bench::recordings()) {
    const std::string nlopt = "TebColdCall/teb_nlopt/" + recording.name;
    const std::string ipopt = "TebColdCall/teb_ipopt/" + recording.name;
    if (!mrpb::selectedByFilter(nlopt) && !mrpb::selectedByFilter(ipopt)) continue;
    std::shared_ptr<const mrpb::ObservationLog> log;
    try {
      log = std::make_shared<const mrpb::ObservationLog>(mrpb::bench::loadRecording(recording));
      if (log->size() == 0) throw mrpb::Error(recording.file.string() + ": no observations");
    } catch (const std::exception& e) {
      mrpb::bench::registerSkipped("TebColdCall/" + recording.name, e.what());
      continue;
    }
    // One iteration per observation: a repetition plans every call of the recording once.
    const auto calls = static_cast<benchmark::IterationCount>(log->size());
    benchmark::RegisterBenchmark(
        nlopt.c_str(),
        [log](benchmark::State& s) { runColdCalls<mrpb::teb::NloptSolver>(s, *log); })
        ->Iterations(calls)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(
        ipopt.c_str(),
        [log](benchmark::State& s) { runColdCalls<mrpb::teb::IpoptSolver>(s, *log); })
        ->Iterations(calls)
        ->Unit(benchmark::kMillisecond);
  }
}

[[maybe_unused]] const bool kColdCalls = mrpb::bench::registerAtStartup(registerColdCalls);
[[maybe_unused]] const bool kRounds = mrpb::bench::registerAtStartup(registerRounds);

}  // namespace

BENCHMARK(BM_TebNloptPlan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebIpoptPlan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebNloptPlanPedestrian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebIpoptPlanPedestrian)->Unit(benchmark::kMillisecond);
