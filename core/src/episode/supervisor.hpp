// move_base's state machine over one goal, as far as it decides what the host does: plan,
// control, or run the next recovery behaviour (docs/presets.md, "Supervision"). The episode
// runner reports what happened and executes the behaviours; this class only keeps the clocks.
#pragma once

#include <cstddef>
#include <optional>

#include "mrpb/episode.hpp"

namespace mrpb {

class Supervisor {
 public:
  // Disabled: never planning-only, never clearing.
  explicit Supervisor(const SupervisionDef& def) : def_(def), planning_(def.enabled) {}

  bool enabled() const { return def_.enabled; }
  // No plan() call until a global plan is found (after a failed command or a recovery).
  bool planning() const { return planning_; }
  // A recovery behaviour is due.
  bool clearing() const { return clearing_; }

  void planFound();
  void planFailed(double t);
  void commandValid(double t);
  void commandMissing(double t);

  // The behaviour to run now, and the sequence moves on (planning again afterwards);
  // std::nullopt when none is left: move_base aborts the goal.
  std::optional<SupervisionDef::Recovery> nextRecovery(double t);

 private:
  enum class Trigger { kPlanning, kControlling };
  void startPlanning(double t);

  SupervisionDef def_;
  bool planning_;
  bool clearing_ = false;
  Trigger trigger_ = Trigger::kPlanning;
  double last_valid_control_ = 0.0;
  double last_valid_plan_ = 0.0;
  std::size_t recovery_index_ = 0;
};

}  // namespace mrpb
