// Savitzky-Golay smoothing of the optimal control sequence: a 9-point quadratic filter whose
// first four inputs, before the sequence starts, are the controls already executed.
#pragma once

#include <array>

#include "mrpb/mppi/rollouts.hpp"

namespace mrpb::mppi {

// The last four controls executed, oldest first.
struct ControlHistory {
  std::array<float, 4> vx{}, wz{};
};

// Smooths every element but the last (which has no neighbours after it to average with;
// the window repeats it instead). Sequences shorter than 21 steps are left as they are: the
// window would span most of them.
void smooth(ControlSequence& u, const ControlHistory& history);

// After `executed` steps of `u` ran, the history ends with them.
void advanceHistory(ControlHistory& history, const ControlSequence& u, int executed);

}  // namespace mrpb::mppi
