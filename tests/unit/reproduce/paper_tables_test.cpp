// The transcription of Tables II-IV: its size and values the paper's text quotes.
#include "mrpb/paper_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace mrpb {
namespace {

TEST(PaperTables, HoldTheTwentyFiveStaticTenPartiallyUnknownAndElevenDynamicTests) {
  int counts[3] = {0, 0, 0};
  for (const PaperTest& t : paperTables()) {
    const int k = std::strcmp(t.family, "static") == 0              ? 0
                  : std::strcmp(t.family, "partially_unknown") == 0 ? 1
                                                                    : 2;
    ++counts[k];
  }
  EXPECT_EQ(counts[0], 25);
  EXPECT_EQ(counts[1], 10);
  EXPECT_EQ(counts[2], 11);
}

TEST(PaperTables, DwaFailsExactlyWhereThePaperPrintsADash) {
  std::vector<std::string> failed;
  for (const PaperTest& t : paperTables()) {
    for (double v : t.teb) EXPECT_FALSE(std::isnan(v)) << t.scenario << " " << t.test;
    if (std::isnan(t.dwa[0])) failed.push_back(std::string(t.scenario) + std::to_string(t.test));
  }
  EXPECT_EQ(failed, (std::vector<std::string>{"maze4", "maze5", "office01add3", "narrow_graph3"}));
}

TEST(PaperTables, FirstAndLastRowsAsPrinted) {
  const auto all = paperTables();
  EXPECT_EQ(all.front().dwa[3], 46.7);  // office02 test 1, C of DWA (ms)
  EXPECT_EQ(all.front().teb[6], 18.84);
  EXPECT_EQ(all.back().dwa[2], 22.1);  // six_people, T of DWA
  EXPECT_EQ(all.back().teb[5], 0.05);
}

}  // namespace
}  // namespace mrpb
