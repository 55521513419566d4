#include "supervisor.hpp"

namespace mrpb {

void Supervisor::startPlanning(double t) {
  planning_ = true;
  last_valid_plan_ = t;
}

// A new plan while the last recovery was set off by planning resets the sequence.
void Supervisor::planFound() {
  planning_ = false;
  if (trigger_ == Trigger::kPlanning) recovery_index_ = 0;
}

// Only while planning: a controlling robot keeps its last plan (move_base's planner thread).
void Supervisor::planFailed(double t) {
  if (!def_.enabled || !planning_ || t <= last_valid_plan_ + def_.planner_patience) return;
  clearing_ = true;
  trigger_ = Trigger::kPlanning;
}

void Supervisor::commandValid(double t) {
  last_valid_control_ = t;
  if (trigger_ == Trigger::kControlling) recovery_index_ = 0;
}

// Within the patience a missing command sends move_base back to planning; past it, to clearing.
void Supervisor::commandMissing(double t) {
  if (!def_.enabled) return;
  if (t > last_valid_control_ + def_.controller_patience) {
    clearing_ = true;
    trigger_ = Trigger::kControlling;
  } else {
    startPlanning(t);
  }
}

std::optional<SupervisionDef::Recovery> Supervisor::nextRecovery(double t) {
  clearing_ = false;
  if (recovery_index_ >= def_.recoveries.size()) return std::nullopt;
  startPlanning(t);
  return def_.recoveries[recovery_index_++];
}

}  // namespace mrpb
