// The design of a parameter sweep: which parameter sets (configurations) of one planner to run.
// A grid design is the cartesian product of explicit value lists and stepped ranges; a random
// or Latin-hypercube design draws N points within the declared (or given) bounds. Every key and
// value is checked against the planner's declared types and ranges before anything runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrpb/param_file.hpp"
#include "mrpb/plugin_loader.hpp"

namespace mrpb {

struct SweepDesignDef {
  // "key=v1,v2,...": one axis of explicit values (a grid axis, or the levels a draw picks from).
  std::vector<std::string> grid;
  // "key=lo:hi:step": an axis lo, lo + step, ... <= hi. Random and LHS designs also take "key"
  // (the declared [min, max], or the choices of a choice or bool parameter) and "key=lo:hi"
  // (any value in between; integers for int parameters).
  std::vector<std::string> ranges;
  int random = 0;          // > 0: this many points drawn uniformly and independently
  int lhs = 0;             // > 0: this many points of a Latin hypercube (one per stratum per axis)
  std::uint64_t seed = 1;  // of the random and LHS draws
  ParamList fixed;         // set in every configuration, before the swept values
};

struct SweepDesign {
  std::vector<std::string> swept;  // the keys that vary, in the order given (grid, then ranges)
  // One parameter list per configuration: `fixed`, then the swept keys. Repeated points (an
  // integer or discrete draw may coincide) are kept once, so there may be fewer than N.
  std::vector<ParamList> configs;
};

// Throws mrpb::Error naming the option, key and value on any bad key, value, range or mix
// (both random and LHS; a grid range without a step; a key swept twice or both fixed and swept).
SweepDesign makeSweepDesign(const PlannerInfo& planner, const SweepDesignDef& def);

}  // namespace mrpb
