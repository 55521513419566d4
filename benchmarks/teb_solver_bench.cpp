// The TEB inner solvers compared on the same recorded band problems: for each solver
// configuration and per-round budget, the objective a round reaches against the time it takes.
//
// Problems: teb_ipopt replays its own recorded episode with MRPB's parameters ("mrpb") or the
// paper's common limits ("paper": max_vel_theta 1.0, acc_lim_x 2.5, acc_lim_theta 3.2), and at
// kPoints calls spread over the episode every round's problem is kept as that call met it (the
// band at the round's start, the call's obstacles, the round's weight multiplier). Each problem is
// solved once to a tight tolerance (ReferenceSolve) from the same start.
//
// Counters, over the problems: gap_rel, the mean of (f - f_ref) / f_ref of the round's result
// (gap_rel_p50, gap_rel_max and gap_rel_min beside it; negative where the solver ended in a lower
// local minimum than the reference; gap_rel_start: the start points' gap); dv_cmd and dw_cmd, the
// mean distance of the command the round's band gives (extractCommand, before saturation) from
// the reference band's, in m/s and rad/s; evaluations (Problem evaluations, Ipopt iterations);
// round_time, the time per problem. One iteration solves every problem once from its start, each
// with a solver object of its own kept across iterations (the planner meets problems of one size
// in a row and keeps its solver; Ipopt sets up afresh for a new size).
//
// Name: TebSolver/<limits>/<configuration>/inner<budget>/<recording>, the budget being what each
// round gets as no_inner_iterations (5 in the planners).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "bench_registration.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_bench.hpp"
#include "mrpb/teb/command.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/obstacles.hpp"
#include "mrpb/teb/reference_solve.hpp"
#include "mrpb/teb/teb_planner.hpp"
#include "observation_recordings.hpp"

namespace {

using mrpb::Twist2;
using mrpb::teb::Band;
using mrpb::teb::IpoptDef;
using mrpb::teb::NloptAlgorithm;
using mrpb::teb::NloptDef;
using mrpb::teb::Problem;
using mrpb::teb::Solver;
using mrpb::teb::SolveReport;
using mrpb::teb::TebConfig;

constexpr int kPoints = 6;  // calls per recording whose rounds are kept
constexpr int kBudgets[] = {1, 2, 5, 10, 20};

// teb_ipopt's solver, keeping the band each round starts from while `capturing`.
class CapturingSolver final : public Solver {
 public:
  SolveReport solve(const Problem& problem, std::vector<double>& z, int max_iterations) override {
    if (capturing) {
      starts.emplace_back();
      problem.store(z.data(), starts.back());
    }
    return ipopt_.solve(problem, z, max_iterations);
  }
  bool capturing = false;
  std::vector<Band> starts;

 private:
  mrpb::teb::IpoptSolver ipopt_;
};

struct RoundProblem {
  std::vector<mrpb::Vec2> obstacles;  // before the problem: it keeps a span of them
  std::unique_ptr<Problem> problem;
  Band start;
  std::vector<double> z0;
  double f_start = 0.0;
  double f_ref = 0.0;
  Twist2 cmd_ref;
};

struct ProblemSet {
  TebConfig cfg;  // before the problems: they keep a reference to it
  std::vector<RoundProblem> rounds;
};

// The command (before saturation) of the band `problem` makes of z, zero when there is none.
Twist2 commandOf(const RoundProblem& r, const std::vector<double>& z, const TebConfig& cfg) {
  Band band = r.start;
  r.problem->store(z.data(), band);
  return mrpb::teb::extractCommand(band, cfg).value_or(Twist2{});
}

void addRounds(ProblemSet& set, const std::vector<Band>& starts, const mrpb_observation& obs,
               int turn) {
  const TebConfig& cfg = set.cfg;
  double multiplier = 1.0;
  for (const Band& band : starts) {
    RoundProblem& r = set.rounds.emplace_back();
    r.obstacles =
        mrpb::teb::costmapObstacles(obs.local_costmap, {obs.pose.x, obs.pose.y, obs.pose.theta},
                                    cfg.costmap_obstacles_behind_robot_dist);
    const mrpb::teb::ProblemInputs in{
        r.obstacles, {}, {}, {obs.velocity.vx, obs.velocity.omega}, turn};
    r.problem = std::make_unique<Problem>(cfg, band, in, multiplier);
    r.start = band;
    r.z0 = r.problem->variables(band);
    r.f_start = r.problem->evaluate(r.z0.data(), nullptr, nullptr);
    multiplier *= cfg.weight_adapt_factor;
  }
}

// The calls at the middles of kPoints equal stretches of the episode.
bool kept(std::size_t call, std::size_t calls) {
  const auto stretch = [calls](std::size_t i) { return 2 * i * kPoints / calls; };
  return call > 0 && stretch(call) % 2 == 1 && stretch(call - 1) % 2 == 0;
}

std::unique_ptr<ProblemSet> recordProblems(const mrpb::ObservationLog& log, const TebConfig& cfg) {
  auto set = std::make_unique<ProblemSet>();
  set->cfg = cfg;
  CapturingSolver solver;
  mrpb::teb::TebPlanner planner(log.robot());
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (const auto path = log.newGlobalPath(i); !path.empty()) {
      planner.setGlobalPath(
          {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()), path.data()});
    }
    solver.capturing = kept(i, log.size());
    solver.starts.clear();
    mrpb_command cmd{sizeof(mrpb_command), {}};
    try {
      planner.plan(cfg, solver, log.observation(i), cmd);
    } catch (const mrpb::NoCommand&) {
      // the band stays as the planner left it
    }
    if (solver.capturing) {
      addRounds(*set, solver.starts, log.observation(i),
                static_cast<int>(planner.stats()[8].value));  // preferred_turn
    }
  }
  mrpb::teb::ReferenceSolve reference;
  for (RoundProblem& r : set->rounds) {
    std::vector<double> z = r.z0;
    const SolveReport rep = reference.solve(*r.problem, z);
    if (!rep.ok) throw mrpb::Error("TebSolver: a reference solve failed");
    r.f_ref = rep.objective;
    r.cmd_ref = commandOf(r, z, set->cfg);
  }
  return set;
}

using SolverFactory = std::function<std::unique_ptr<Solver>()>;

struct Configuration {
  const char* name;
  SolverFactory make;
};

SolverFactory ipopt(IpoptDef def) {
  return [def] {
    auto s = std::make_unique<mrpb::teb::IpoptSolver>();
    s->configure(def);
    return s;
  };
}

SolverFactory nlopt(NloptDef def) {
  return [def] {
    auto s = std::make_unique<mrpb::teb::NloptSolver>();
    s->configure(def);
    return s;
  };
}

// NLopt's algorithm on the band's own variables, with the old teb_nlopt's 3 evaluations per
// inner iteration.
SolverFactory direct(NloptAlgorithm a) {
  NloptDef def;
  def.algorithm = a;
  def.gauss_newton = false;
  def.evaluation_factor = 3.0;
  return nlopt(def);
}

// teb_nlopt's default with one field changed.
SolverFactory whitened(void (*change)(NloptDef&)) {
  NloptDef def;
  change(def);
  return nlopt(def);
}

const std::vector<Configuration>& configurations() {
  using A = NloptAlgorithm;
  static const std::vector<Configuration> list = {
      {"teb_ipopt", ipopt(IpoptDef{})},
      {"teb_nlopt", nlopt(NloptDef{})},
      {"lbfgs", direct(A::kLbfgs)},  // teb_nlopt before
      {"slsqp", direct(A::kSlsqp)},
      {"tnewton", direct(A::kTnewton)},
      {"tnewton_precond_restart", direct(A::kTnewtonPrecondRestart)},
      {"mma", direct(A::kMma)},
      {"ccsaq", direct(A::kCcsaq)},
      {"var2", direct(A::kVar2)},
      {"gn_one_run", whitened([](NloptDef& d) { d.run_evaluations = 0; })},
      {"gn_run1", whitened([](NloptDef& d) { d.run_evaluations = 1; })},
      {"gn_run4", whitened([](NloptDef& d) { d.run_evaluations = 4; })},
      {"gn_damping1", whitened([](NloptDef& d) { d.damping = 1.0; })},
      {"gn_damping100", whitened([](NloptDef& d) { d.damping = 100.0; })},
      {"gn_slsqp", whitened([](NloptDef& d) { d.algorithm = A::kSlsqp; })},
      {"gn_tnewton", whitened([](NloptDef& d) { d.algorithm = A::kTnewton; })},
      {"gn_ccsaq", whitened([](NloptDef& d) { d.algorithm = A::kCcsaq; })},
      {"gn_var2", whitened([](NloptDef& d) { d.algorithm = A::kVar2; })},
  };
  return list;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

void runSolver(benchmark::State& state, const ProblemSet& set, const Configuration& config,
               int budget) {
  std::vector<std::unique_ptr<Solver>> solvers;
  for (std::size_t k = 0; k < set.rounds.size(); ++k) solvers.push_back(config.make());
  std::vector<std::vector<double>> results(set.rounds.size());
  std::vector<double> gaps, evaluations;
  int failures = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < set.rounds.size(); ++k) {
      std::vector<double>& z = results[k];
      z = set.rounds[k].z0;
      const SolveReport rep = solvers[k]->solve(*set.rounds[k].problem, z, budget);
      failures += !rep.ok;
      gaps.push_back(mrpb::teb::relativeGap(rep.objective, set.rounds[k].f_ref));
      evaluations.push_back(rep.iterations);
    }
  }
  std::vector<double> start_gaps, dv, dw;
  for (std::size_t k = 0; k < set.rounds.size(); ++k) {
    const RoundProblem& r = set.rounds[k];
    start_gaps.push_back(mrpb::teb::relativeGap(r.f_start, r.f_ref));
    const Twist2 cmd = commandOf(r, results[k], set.cfg);
    dv.push_back(std::abs(cmd.v - r.cmd_ref.v));
    dw.push_back(std::abs(cmd.omega - r.cmd_ref.omega));
  }
  state.counters["gap_rel"] = mean(gaps);
  state.counters["gap_rel_p50"] = mrpb::percentile(gaps, 0.5);
  state.counters["gap_rel_max"] = *std::max_element(gaps.begin(), gaps.end());
  state.counters["gap_rel_min"] = *std::min_element(gaps.begin(), gaps.end());
  state.counters["gap_rel_start"] = mean(start_gaps);
  state.counters["dv_cmd"] = mean(dv);
  state.counters["dw_cmd"] = mean(dw);
  state.counters["evaluations"] = mean(evaluations);
  state.counters["failures"] = failures;
  state.counters["rounds"] = static_cast<double>(set.rounds.size());
  state.counters["round_time"] = benchmark::Counter(
      static_cast<double>(gaps.size()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

TebConfig limits(bool paper) {
  TebConfig cfg;  // MRPB's parameters
  if (paper) {    // the paper's Table I
    cfg.max_vel_theta = 1.0;
    cfg.acc_lim_x = 2.5;
    cfg.acc_lim_theta = 3.2;
  }
  return cfg;
}

std::string benchName(const char* limits_name, const Configuration& c, int budget,
                      const std::string& recording) {
  return std::string("TebSolver/") + limits_name + "/" + c.name + "/inner" +
         std::to_string(budget) + "/" + recording;
}

bool anySelected(const char* limits_name, const std::string& recording) {
  for (const Configuration& c : configurations())
    for (int budget : kBudgets)
      if (mrpb::selectedByFilter(benchName(limits_name, c, budget, recording))) return true;
  return false;
}

void registerSet(const mrpb::bench::Recording& recording, const char* limits_name, bool paper) {
  if (!anySelected(limits_name, recording.name)) return;
  std::shared_ptr<const ProblemSet> set;
  try {
    const mrpb::ObservationLog log = mrpb::bench::loadRecording(recording);
    if (log.size() == 0) throw mrpb::Error(recording.file.string() + ": no observations");
    set = recordProblems(log, limits(paper));
  } catch (const std::exception& e) {
    mrpb::bench::registerSkipped(std::string("TebSolver/") + limits_name + "/" + recording.name,
                                 e.what());
    return;
  }
  for (const Configuration& c : configurations())
    for (int budget : kBudgets) {
      const std::string name = benchName(limits_name, c, budget, recording.name);
      if (!mrpb::selectedByFilter(name)) continue;
      benchmark::RegisterBenchmark(name.c_str(), [set, &c, budget](benchmark::State& s) {
        runSolver(s, *set, c, budget);
      })->Unit(benchmark::kMillisecond);
    }
}

void registerSolvers() {
  for (const auto& recording : mrpb::bench::recordings("teb_ipopt")) {
    registerSet(recording, "mrpb", false);
    registerSet(recording, "paper", true);
  }
}

[[maybe_unused]] const bool kRegistered = mrpb::bench::registerAtStartup(registerSolvers);

}  // namespace
