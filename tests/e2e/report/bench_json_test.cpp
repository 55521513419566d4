// `mrpb report --bench-json`: a Google Benchmark JSON of mrpb_bench's param_scaling benchmarks
// (a real run, trimmed: param_scaling_sample.json) becomes a table of every median point and a
// plot of time against each parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The report's plots need the python3 it runs (report_command.cpp) to have matplotlib.
bool haveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = at; i < at + 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[i]);
  return v;
}

// The i-th of the "|"-separated fields of a row.
std::string field(const std::string& row, int i) {
  std::stringstream in(row);
  std::string f;
  for (int k = 0; k <= i; ++k) std::getline(in, f, '|');
  return f;
}

// "planner|param|value|mean|p50|p95" (ms) of every median aggregate, as the report shows them.
std::set<std::string> medianRows(const fs::path& bench_json) {
  // Google Benchmark writes NaN (not JSON) for 0/0 aggregates, e.g. the cv of a counter that is
  // 0 in every repetition; the report's Python reads it, nlohmann needs null.
  const std::string text = std::regex_replace(
      readFile(bench_json), std::regex(R"(:\s*-?(NaN|nan|inf|Infinity)\b)"), ": null");
  const auto data = nlohmann::json::parse(text);
  const std::regex name(R"(param_scaling/([^/]+)/([^/=]+)=([^/_]+))");
  std::set<std::string> rows;
  for (const auto& b : data.at("benchmarks")) {
    if (b.value("aggregate_name", "") != "median") continue;
    std::smatch m;
    const std::string run = b.at("run_name");
    if (!std::regex_search(run, m, name)) continue;
    char ms[96];  // time_unit is ms
    std::snprintf(ms, sizeof ms, "%.3f|%.3f|%.3f", b.at("real_time").get<double>(),
                  b.at("p50_ms").get<double>(), b.at("p95_ms").get<double>());
    rows.insert(m[1].str() + "|" + m[2].str() + "|" + m[3].str() + "|" + ms);
  }
  return rows;
}

TEST(BenchJsonReport, TablesEveryMedianAndPlotsTimeAgainstEachParameter) {
  if (!haveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const fs::path dir = mrpb::testing::freshDir("report-bench");
  mrpb::SuiteDef def;
  def.scenarios = {mrpb::testing::writeCorridorScenario(dir)};
  def.planners = {{"pure_pursuit_c", {}}};
  def.db = dir / "results.db";
  def.progress = false;
  ASSERT_EQ(mrpb::runSuite(def).ran, 1);
  const fs::path out = dir / "report";
  const std::string cmd = std::string(MRPB_CLI) + " report " + def.db.string() + " --out " +
                          out.string() + " --bench-json " + MRPB_BENCH_SAMPLE + " > " +
                          (dir / "report.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir / "report.txt");

  const std::set<std::string> expected = medianRows(MRPB_BENCH_SAMPLE);
  ASSERT_GE(expected.size(), 6u);
  // Table rows: "| planner | param | value | mean | p50 | p95 |".
  std::set<std::string> shown;
  const std::string table = readFile(out / "tables" / "param_scaling.md");
  const std::regex row(
      R"(\| ([a-z_]+) \| ([a-z_]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|)");
  for (std::sregex_iterator it(table.begin(), table.end(), row), end; it != end; ++it)
    shown.insert((*it)[1].str() + "|" + (*it)[2].str() + "|" + (*it)[3].str() + "|" +
                 (*it)[4].str() + "|" + (*it)[5].str() + "|" + (*it)[6].str());
  EXPECT_EQ(shown, expected);

  const std::string png = readFile(out / "plots" / "param_scaling.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  // IHDR width and height (px): a grid of at most 3 panels a row, each at least 300 px square.
  std::set<std::string> params;
  for (const std::string& r : expected) params.insert(field(r, 1));
  const auto n = static_cast<std::uint32_t>(params.size());
  EXPECT_GE(bigEndian32(png, 16), 300u * std::min(n, 3u));
  EXPECT_GE(bigEndian32(png, 20), 300u * ((n + 2) / 3));
  EXPECT_NE(readFile(out / "index.html").find("plots/param_scaling.png"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
