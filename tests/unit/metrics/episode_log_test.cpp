#include "mrpb/episode_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

class EpisodeLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mrpb_episode_log_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& contents) const {
    const fs::path p = dir_ / "log.txt";
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

  std::string readError(const std::string& contents, LogFormat format) const {
    try {
      readEpisodeLog(write(contents), format);
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no exception for:\n" << contents;
    return "";
  }

  fs::path dir_;
};

std::vector<LogRow> awkwardRows() {
  return {
      {0.0, 0.1, 1.0 / 3.0, -M_PI, 0.55, -1.0, 0.17, 1.234e-5, kInf, kInf, 0.1699999, 0.2, 0.11},
      {0.2, -0.0, 5e-324, 1e300, -0.2, 2.0 / 7.0, 12.3456789012345678, 0.19999999999999998, 0.45,
       3.0000000000000004, 1e-300, 12.5, 0.0},
      {0.4, 123456.789, -7.5e-9, 6.283185307179586, 0.0, 0.0, 0.0, 0.0, 0.0, -kInf, kInf,
       std::nan(""), std::nan("")},
  };
}

bool bitEqual(const LogRow& a, const LogRow& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST_F(EpisodeLogTest, CsvRoundTripIsBitExact) {
  const auto rows = awkwardRows();
  const fs::path p = dir_ / "log.csv";
  writeEpisodeLog(p, rows, LogFormat::kCsv);
  const auto back = readEpisodeLog(p, LogFormat::kCsv);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_TRUE(bitEqual(back[i], rows[i])) << i;
}

TEST_F(EpisodeLogTest, MrpbRoundTripIsBitExactInItsEightColumns) {
  auto rows = awkwardRows();
  const fs::path p = dir_ / "log.txt";
  writeEpisodeLog(p, rows, LogFormat::kMrpb);
  const auto back = readEpisodeLog(p, LogFormat::kMrpb);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // The d column is MRPB's clearance (ours where it was not measured), read into both.
    if (std::isnan(rows[i].d_mrpb)) rows[i].d_mrpb = rows[i].d;
    rows[i].d = rows[i].d_mrpb;
    rows[i].person_d = rows[i].ttc = rows[i].d_min = kInf;  // not part of the format
    rows[i].travel = std::nan("");
    EXPECT_TRUE(bitEqual(back[i], rows[i])) << i;
  }
}

TEST_F(EpisodeLogTest, WritesTheDocumentedLayout) {
  const std::vector<LogRow> rows = {
      {0.2, 1.5, -2, 0.25, 0.5, -1, 0.75, 0.0125, 2.5, kInf, 0.7, 0.8, 0.11}};
  writeEpisodeLog(dir_ / "a.txt", rows, LogFormat::kMrpb);
  writeEpisodeLog(dir_ / "a.csv", rows, LogFormat::kCsv);
  std::stringstream mrpb;
  mrpb << std::ifstream(dir_ / "a.txt").rdbuf();
  EXPECT_EQ(mrpb.str(), "0.2 1.5 -2 0.25 0.5 -1 0.8 0.0125\n") << "MRPB's d is d_mrpb";
  std::stringstream csv;
  csv << std::ifstream(dir_ / "a.csv").rdbuf();
  EXPECT_EQ(csv.str(),
            "t,x,y,theta,v,omega,d,c,person_d,ttc,d_min,d_mrpb,travel\n"
            "0.2,1.5,-2,0.25,0.5,-1,0.75,0.0125,2.5,inf,0.7,0.8,0.11\n");
  // The temporaries were renamed away.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(EpisodeLogTest, EmptyLogRoundTrips) {
  writeEpisodeLog(dir_ / "e.csv", {}, LogFormat::kCsv);
  EXPECT_TRUE(readEpisodeLog(dir_ / "e.csv", LogFormat::kCsv).empty());
  writeEpisodeLog(dir_ / "e.txt", {}, LogFormat::kMrpb);
  EXPECT_TRUE(readEpisodeLog(dir_ / "e.txt", LogFormat::kMrpb).empty());
}

TEST_F(EpisodeLogTest, MrpbReaderSkipsBlankAndCommentLinesAndAcceptsTabsAndCrlf) {
  const auto rows =
      readEpisodeLog(write("# t x y ...\n\n1 2\t3 4 5 6 7 8\r\n  \n"), LogFormat::kMrpb);
  ASSERT_EQ(rows.size(), 1U);
  const LogRow& r = rows[0];
  EXPECT_EQ(r.t, 1);
  EXPECT_EQ(r.theta, 4);
  EXPECT_EQ(r.d, 7);
  EXPECT_EQ(r.d_mrpb, 7);
  EXPECT_EQ(r.c, 8);
}

TEST_F(EpisodeLogTest, CsvColumnsMayComeInAnyOrderAndTheLaterColumnsAreOptional) {
  const auto rows =
      readEpisodeLog(write("c,d,omega,v,theta,y,x,t\n8,7,6,5,4,3,2,1\n"), LogFormat::kCsv);
  ASSERT_EQ(rows.size(), 1U);
  LogRow expected{1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_TRUE(bitEqual(rows[0], expected));
  EXPECT_TRUE(std::isnan(rows[0].d_mrpb) && std::isnan(rows[0].travel));
  EXPECT_TRUE(std::isinf(rows[0].d_min) && std::isinf(rows[0].person_d));
}

TEST_F(EpisodeLogTest, MalformedMrpbLinesNameFileLineAndExpectation) {
  EXPECT_THAT(readError("0 0 0 0 0 0 0 0\n1 2 3 4 5 6 7\n", LogFormat::kMrpb),
              HasSubstr("log.txt:2: expected 8 fields (t x y theta v omega d c), found 7"));
  EXPECT_THAT(readError("0 0 0 0 0 0 0 0 0\n", LogFormat::kMrpb),
              HasSubstr("log.txt:1: expected 8 fields"));
  EXPECT_THAT(readError("\n0 0 abc 0 0 0 0 0\n", LogFormat::kMrpb),
              HasSubstr("log.txt:2: field 'y': expected a number, found 'abc'"));
  EXPECT_THAT(readError("0 0 0 0 0 0 0 1.5x\n", LogFormat::kMrpb),
              HasSubstr(":1: field 'c': expected a number, found '1.5x'"));
}

TEST_F(EpisodeLogTest, MalformedCsvNamesFileLineAndExpectation) {
  const std::string header = "t,x,y,theta,v,omega,d,c,person_d,ttc\n";
  EXPECT_THAT(readError(header + "1,2,3,4,5,6,7,8,9\n", LogFormat::kCsv),
              HasSubstr("log.txt:2: expected 10 fields (t x y theta v omega d c person_d ttc), "
                        "found 9"));
  EXPECT_THAT(readError(header + "1,2,3,4,5,6,7,8,,10\n", LogFormat::kCsv),
              HasSubstr(":2: field 'person_d': expected a number, found ''"));
  EXPECT_THAT(readError("t,x,y,theta,v,omega,d,c,speed\n", LogFormat::kCsv),
              HasSubstr("log.txt:1: unknown CSV column 'speed'"));
  EXPECT_THAT(readError("t,x,y,theta,v,omega,d\n", LogFormat::kCsv),
              HasSubstr(":1: CSV header lacks the column 'c'"));
  EXPECT_THAT(readError("t,x,x,y,theta,v,omega,d,c\n", LogFormat::kCsv),
              HasSubstr("column 'x' appears twice"));
  EXPECT_THAT(readError("", LogFormat::kCsv), HasSubstr("log.txt: missing the CSV header"));
}

TEST_F(EpisodeLogTest, MissingFile) {
  try {
    readEpisodeLog(dir_ / "absent.csv", LogFormat::kCsv);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.csv: cannot open"));
  }
}

TEST_F(EpisodeLogTest, UnwritableTargetThrowsNamingTheFile) {
  EXPECT_THROW(writeEpisodeLog(dir_ / "no" / "such" / "dir.csv", {}, LogFormat::kCsv), Error);
}

}  // namespace
}  // namespace mrpb
