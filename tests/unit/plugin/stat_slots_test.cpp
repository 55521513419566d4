// plugins/common's named statistic slots: set by name, viewed in declaration order, reset to
// their starting values, and filled from another planner's statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrpb/plugin/stat_slots.hpp"

namespace {

enum class Slot { kMode, kCost, kGap, kCount };

mrpb::plugin::StatSlots<Slot> slots() {
  return mrpb::plugin::StatSlots<Slot>{mrpb::Stat{"mode", 0.0}, mrpb::Stat{"cost", -7.0},
                                       mrpb::Stat{"gap", std::nan("")}};
}

TEST(StatSlots, AreSetByNameAndViewedInOrder) {
  auto s = slots();
  s[Slot::kCost] = 2.5;
  s[Slot::kMode] = 1.0;
  const auto v = s.view();
  ASSERT_EQ(v.size(), 3u);
  EXPECT_STREQ(v[0].name, "mode");
  EXPECT_STREQ(v[1].name, "cost");
  EXPECT_STREQ(v[2].name, "gap");
  EXPECT_EQ(v[0].value, 1.0);
  EXPECT_EQ(v[1].value, 2.5);
}

TEST(StatSlots, ResetRestoresTheStartingValues) {
  auto s = slots();
  s[Slot::kCost] = 2.5;
  s[Slot::kGap] = 3.0;
  s.reset();
  EXPECT_EQ(s[Slot::kCost], -7.0);
  EXPECT_TRUE(std::isnan(s[Slot::kGap]));
}

TEST(StatSlots, CopyFromFillsTheSlotsThatExist) {
  auto s = slots();
  const std::vector<mrpb::Stat> other = {{"a", 4.0}, {"b", 5.0}, {"c", 6.0}};
  s.copyFrom(Slot::kCost, other);  // two slots from kCost on: the third value has none
  EXPECT_EQ(s[Slot::kMode], 0.0);
  EXPECT_EQ(s[Slot::kCost], 4.0);
  EXPECT_EQ(s[Slot::kGap], 5.0);
  EXPECT_STREQ(s.view()[1].name, "cost");  // names stay the slots' own
}

}  // namespace
