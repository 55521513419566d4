// move_base's clocks: patience, recovery order, resets, abort.
#include "supervisor.hpp"

#include <gtest/gtest.h>

namespace mrpb {
namespace {

using R = SupervisionDef::Recovery;

SupervisionDef enabled() {
  SupervisionDef d;
  d.enabled = true;
  return d;
}

TEST(Supervisor, DisabledNeverPlansOnlyOrClears) {
  Supervisor s(SupervisionDef{});
  s.commandMissing(100.0);
  s.planFailed(100.0);
  EXPECT_FALSE(s.planning());
  EXPECT_FALSE(s.clearing());
}

TEST(Supervisor, StartsPlanningAndAMissingCommandWithinPatienceReplans) {
  Supervisor s(enabled());
  EXPECT_TRUE(s.planning());
  s.planFound();
  EXPECT_FALSE(s.planning());
  s.commandValid(1.0);
  s.commandMissing(10.0);
  EXPECT_TRUE(s.planning()) << "move_base goes back to planning";
  EXPECT_FALSE(s.clearing());
  s.planFound();
  s.commandMissing(16.2);  // 15.2 s after the last valid command
  EXPECT_TRUE(s.clearing());
}

TEST(Supervisor, RecoveriesRunInOrderThenTheGoalIsAborted) {
  Supervisor s(enabled());
  s.planFound();
  s.commandMissing(15.2);
  ASSERT_TRUE(s.clearing());
  EXPECT_EQ(s.nextRecovery(15.2), R::kConservativeReset);
  EXPECT_TRUE(s.planning());
  s.planFound();
  s.commandMissing(15.4);  // the last valid command is still 15.4 s old: straight to clearing
  EXPECT_EQ(s.nextRecovery(15.4), R::kRotate);
  s.planFound();
  s.commandMissing(22.0);
  EXPECT_EQ(s.nextRecovery(22.0), R::kAggressiveReset);
  s.planFound();
  s.commandMissing(22.2);
  EXPECT_EQ(s.nextRecovery(22.2), std::nullopt);
}

TEST(Supervisor, AValidCommandStartsTheSequenceAgain) {
  Supervisor s(enabled());
  s.planFound();
  s.commandMissing(15.2);
  EXPECT_EQ(s.nextRecovery(15.2), R::kConservativeReset);
  s.planFound();
  s.commandValid(15.4);
  s.commandMissing(31.0);
  EXPECT_EQ(s.nextRecovery(31.0), R::kConservativeReset);
}

TEST(Supervisor, PlannerPatienceCountsOnlyWhilePlanning) {
  Supervisor s(enabled());
  s.planFailed(4.0);
  EXPECT_FALSE(s.clearing());
  s.planFailed(5.2);
  EXPECT_TRUE(s.clearing());
  EXPECT_EQ(s.nextRecovery(5.2), R::kConservativeReset);
  s.planFound();
  s.planFailed(100.0);
  EXPECT_FALSE(s.clearing()) << "a controlling robot keeps its last plan";
}

}  // namespace
}  // namespace mrpb
