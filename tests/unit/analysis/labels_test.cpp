// One labelling rule for tables, plots and comparisons.
#include <gtest/gtest.h>

#include "episode_rows.hpp"

namespace {

using mrpb::testing::episode;

std::vector<std::string> labels(std::vector<mrpb::EpisodeRow> rows) {
  mrpb::assignLabels(rows);
  std::vector<std::string> out;
  for (const auto& e : rows) out.push_back(e.label);
  return out;
}

TEST(Labels, AreThePlannerIdWhenItHasOneConfigurationAndOnePreset) {
  auto a = episode(1, "dwa", "test1", 1, "success", 1, 1);
  auto b = episode(2, "teb", "test1", 1, "success", 1, 1);
  EXPECT_EQ(labels({a, b, a}), (std::vector<std::string>{"dwa", "teb", "dwa"}));
}

TEST(Labels, AddSixHexOfTheConfigurationWherePlannersHaveSeveral) {
  auto a = episode(1, "dwa", "test1", 1, "success", 1, 1);
  auto b = a, c = episode(3, "teb", "test1", 1, "success", 1, 1);
  a.config_id = "0123456789ab";
  b.config_id = "fedcba987654";
  EXPECT_EQ(labels({a, b, c}), (std::vector<std::string>{"dwa@012345", "dwa@fedcba", "teb"}));
}

TEST(Labels, UseAllTwelveHexWhenSixDoNotTellConfigurationsApart) {
  auto a = episode(1, "dwa", "test1", 1, "success", 1, 1);
  auto b = a;
  a.config_id = "abcdef000001";
  b.config_id = "abcdef000002";
  EXPECT_EQ(labels({a, b}), (std::vector<std::string>{"dwa@abcdef000001", "dwa@abcdef000002"}));
}

TEST(Labels, AddThePresetWhereTheEpisodesHoldSeveral) {
  auto a = episode(1, "dwa", "test1", 1, "success", 1, 1);
  auto b = a, c = episode(3, "teb", "test1", 1, "success", 1, 1);
  a.preset = "paper";
  b.preset = "none";
  c.preset = "paper";
  b.config_id = "fedcba987654";
  EXPECT_EQ(labels({a, b, c}),
            (std::vector<std::string>{"dwa@000000[paper]", "dwa@fedcba[none]", "teb[paper]"}));
  std::vector<mrpb::EpisodeRow> rows = {c, a, b, a};
  mrpb::assignLabels(rows);
  EXPECT_EQ(mrpb::labelsOf(rows),
            (std::vector<std::string>{"dwa@000000[paper]", "dwa@fedcba[none]", "teb[paper]"}));
}

TEST(Labels, AddSixHexOfTheSetupWhereOneLabelWouldSpanSeveral) {
  auto a = episode(1, "dwa", "test1", 1, "success", 1, 1);
  auto b = a, c = episode(3, "teb", "test1", 1, "success", 1, 1);
  a.setup_id = "111111aaaaaa";
  b.setup_id = "222222bbbbbb";
  c.setup_id = "333333cccccc";  // teb has one setup: its label needs none
  EXPECT_EQ(labels({a, b, c}), (std::vector<std::string>{"dwa#111111", "dwa#222222", "teb"}));
}

}  // namespace
