#include "mrpb/episode_result.hpp"

#include <array>
#include <cstddef>
#include <string>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

constexpr std::array<std::string_view, 10> kOutcomeNames = {
    "success",         "collision", "timeout", "no_progress", "planner_error",
    "invalid_command", "crash",     "hang",    "aborted",     "oom"};
constexpr std::array<std::string_view, 3> kRecoveryNames = {"conservative_reset", "rotate",
                                                            "aggressive_reset"};

}  // namespace

std::string_view outcomeName(Outcome outcome) { return kOutcomeNames[static_cast<int>(outcome)]; }

Outcome outcomeFromName(std::string_view name) {
  for (std::size_t i = 0; i < kOutcomeNames.size(); ++i)
    if (kOutcomeNames[i] == name) return static_cast<Outcome>(i);
  throw Error("unknown outcome '" + std::string(name) + "'");
}

std::string_view recoveryName(Recovery recovery) {
  return kRecoveryNames[static_cast<int>(recovery)];
}

Recovery recoveryFromName(std::string_view name) {
  for (std::size_t i = 0; i < kRecoveryNames.size(); ++i)
    if (kRecoveryNames[i] == name) return static_cast<Recovery>(i);
  throw Error("unknown recovery behaviour '" + std::string(name) + "'");
}

}  // namespace mrpb
