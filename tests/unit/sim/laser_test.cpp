#include "mrpb/laser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "mrpb/error.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb_test_data.hpp"
#include "test_grids.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Ranges are floats: a few ulp at 10 m.
constexpr double kRangeTol = 2e-5;

// Default beams: index 540 looks straight ahead, one index is 0.25 deg.
constexpr std::size_t kAhead = 540;
std::size_t beamAt(int degrees) {
  return static_cast<std::size_t>(static_cast<int>(kAhead) + 4 * degrees);
}

// 10 x 10 m room, 0.1 m cells, walls one cell thick: free space is x, y in [0.1, 9.9].
const OccupancyGrid& room() {
  static const OccupancyGrid g = testing::walledRoom(100, 100, 0.1);
  return g;
}

LaserScan scanOf(const Laser& laser, const Pose2& pose,
                 std::span<const PedestrianState> peds = {}) {
  LaserScan s;
  laser.scan(pose, peds, s);
  return s;
}

TEST(Laser, FillsTheScanDescription) {
  const Laser laser({}, room());
  const LaserScan s = scanOf(laser, {3.0, 4.0, 0.2});
  ASSERT_EQ(s.ranges.size(), 1081u);
  EXPECT_DOUBLE_EQ(s.angle_min, -0.75 * std::numbers::pi);
  EXPECT_NEAR(s.angleOf(1080), 0.75 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(s.angle_increment, std::numbers::pi / 720.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.range_min, 0.1);
  EXPECT_DOUBLE_EQ(s.range_max, 30.0);
  EXPECT_DOUBLE_EQ(s.origin.theta, 0.2);
}

TEST(Laser, RangesToTheWallsOfARoom) {
  const Laser laser({}, room());
  const LaserScan s = scanOf(laser, {3.0, 4.0, 0.0});
  EXPECT_NEAR(s.ranges[beamAt(0)], 6.9, kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(90)], 5.9, kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(-90)], 3.9, kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(45)], 5.9 * std::sqrt(2.0), kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(135)], 2.9 * std::sqrt(2.0), kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(-135)], 2.9 * std::sqrt(2.0), kRangeTol);
  // 30 deg: the far wall x = 9.9 at 6.9 / cos 30.
  EXPECT_NEAR(s.ranges[beamAt(30)], 6.9 / std::cos(std::numbers::pi / 6.0), kRangeTol);
}

TEST(Laser, BeamsTurnWithTheSensor) {
  const Laser laser({}, room());
  const LaserScan s = scanOf(laser, {3.0, 4.0, 0.5 * std::numbers::pi});
  EXPECT_NEAR(s.ranges[beamAt(0)], 5.9, kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(-90)], 6.9, kRangeTol);
  EXPECT_NEAR(s.ranges[beamAt(90)], 2.9, kRangeTol);
}

TEST(Laser, SensorOutsideTheGridSeesItsEdge) {
  const Laser laser({}, room());
  const LaserScan s = scanOf(laser, {-1.0, 4.0, 0.0});
  EXPECT_NEAR(s.ranges[beamAt(0)], 1.0, kRangeTol);
  EXPECT_EQ(s.ranges[beamAt(-135)], kInf);
}

TEST(Laser, PedestrianDiscInFront) {
  const Laser laser({}, room());
  const PedestrianState p{{5.0, 4.0}, {0.0, 0.0}, 0.25};
  const LaserScan walls = scanOf(laser, {3.0, 4.0, 0.0});
  const LaserScan s = scanOf(laser, {3.0, 4.0, 0.0}, {&p, 1});
  EXPECT_NEAR(s.ranges[kAhead], 1.75, kRangeTol);
  const double a = std::numbers::pi / 720.0;  // one beam off the centre
  EXPECT_NEAR(s.ranges[kAhead + 1],
              2.0 * std::cos(a) - std::sqrt(0.0625 - 4.0 * std::sin(a) * std::sin(a)), kRangeTol);
  // The disc subtends asin(0.25 / 2) = 7.18 deg each side: beams 540 +- 28 hit it, no others.
  int changed = 0;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) changed += s.ranges[i] != walls.ranges[i];
  EXPECT_EQ(changed, 57);
  EXPECT_NE(s.ranges[kAhead - 28], walls.ranges[kAhead - 28]);
  EXPECT_EQ(s.ranges[kAhead + 29], walls.ranges[kAhead + 29]);
}

TEST(Laser, PedestrianBehindTheSensorOrAcrossTheAngleWrap) {
  const Laser laser({}, room());
  const PedestrianState p{{1.5, 4.0}, {0.0, 0.0}, 0.25};
  const LaserScan walls = scanOf(laser, {3.0, 4.0, 0.0});
  EXPECT_EQ(scanOf(laser, {3.0, 4.0, 0.0}, {&p, 1}).ranges, walls.ranges);  // outside the 270 deg
  for (double theta : {std::numbers::pi, -std::numbers::pi + 1e-9, std::numbers::pi - 1e-9}) {
    const LaserScan s = scanOf(laser, {3.0, 4.0, theta}, {&p, 1});
    EXPECT_NEAR(s.ranges[kAhead], 1.25, kRangeTol) << theta;
    EXPECT_LT(s.ranges[kAhead + 20], 2.0) << theta;
    EXPECT_LT(s.ranges[kAhead - 20], 2.0) << theta;
  }
}

TEST(Laser, ReturnsCloserThanRangeMinAreMinusInfinity) {
  const Laser laser({}, room());
  EXPECT_EQ(scanOf(laser, {0.15, 4.0, std::numbers::pi}).ranges[kAhead], -kInf);
  const PedestrianState around{{3.0, 4.0}, {0.0, 0.0}, 0.3};
  const LaserScan inside = scanOf(laser, {3.1, 4.0, 0.0}, {&around, 1});
  EXPECT_TRUE(
      std::all_of(inside.ranges.begin(), inside.ranges.end(), [](float r) { return r == -kInf; }));
}

TEST(Laser, NothingWithinRangeMaxIsPlusInfinity) {
  LaserDef def;
  def.range_max = 5.0;
  const Laser short_range(def, room());
  const LaserScan s = scanOf(short_range, {3.0, 4.0, 0.0});
  EXPECT_EQ(s.ranges[beamAt(0)], kInf);
  EXPECT_NEAR(s.ranges[beamAt(-90)], 3.9, kRangeTol);
  OccupancyGrid open = room();
  for (int y = 0; y < 100; ++y) open.at(99, y) = kOccupancyFree;
  EXPECT_EQ(scanOf(Laser({}, open), {3.0, 4.0, 0.0}).ranges[beamAt(0)], kInf);
}

TEST(Laser, LongRaysAcrossMoreThan255FreeCells) {
  // 32 x 1.2 m corridor of 4 cm cells, a wall at x = 28 m; the free squares saturate at 255.
  OccupancyGrid g = testing::makeMap(800, 30, 0.04, kOccupancyFree);
  for (int y = 0; y < 30; ++y) g.at(700, y) = kOccupancyOccupied;
  const LaserScan s = scanOf(Laser({}, g), {0.5, 0.6, 0.0});
  EXPECT_NEAR(s.ranges[kAhead], 27.5, kRangeTol);
  EXPECT_NEAR(s.ranges[kAhead + 1], 27.5 / std::cos(std::numbers::pi / 720.0), kRangeTol);
}

// The entry parameter of the ray into the cell's square, or +inf (exact slab test).
double slabEntry(double ox, double oy, double dx, double dy, double x0, double y0, double x1,
                 double y1) {
  double enter = 0.0;
  double exit = kInf;
  const auto slab = [&](double o, double d, double lo, double hi) {
    if (d == 0.0) return o >= lo && o <= hi;
    double t0 = (lo - o) / d;
    double t1 = (hi - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
    return enter <= exit;
  };
  return slab(ox, dx, x0, x1) && slab(oy, dy, y0, y1) ? enter : kInf;
}

// What the laser must report for a true distance.
double reported(double d, const LaserDef& def) {
  if (d > def.range_max) return kInf;
  if (d < def.range_min) return -kInf;
  return d;
}

void expectRange(float actual, double expected, std::size_t beam) {
  if (std::isinf(expected)) {
    EXPECT_EQ(actual, expected) << "beam " << beam;
  } else {
    EXPECT_NEAR(actual, expected, kRangeTol) << "beam " << beam;
  }
}

Pose2 randomFreePose(const OccupancyGrid& g, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    const double x = g.info.origin_x + u(rng) * g.info.sizeX();
    const double y = g.info.origin_y + u(rng) * g.info.sizeY();
    const int mx = g.info.worldToMapX(x);
    const int my = g.info.worldToMapY(y);
    if (g.info.contains(mx, my) && !isObstacleCell(g.at(mx, my))) {
      return {x, y, (u(rng) * 2.0 - 1.0) * std::numbers::pi};
    }
  }
}

TEST(Laser, MatchesExactBruteForceOnRandomGrids) {
  LaserDef def;
  def.range_max = 4.0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const OccupancyGrid g = testing::randomGrid(60, 50, 0.1, 0.02 * seed, seed);
    const Laser laser(def, g);
    std::mt19937 rng(seed);
    for (int k = 0; k < 4; ++k) {
      const Pose2 pose = randomFreePose(g, rng);
      const LaserScan s = scanOf(laser, pose);
      for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        const double a = pose.theta + s.angleOf(i);
        double best = kInf;
        for (int my = 0; my < g.info.height; ++my) {
          for (int mx = 0; mx < g.info.width; ++mx) {
            if (!isObstacleCell(g.at(mx, my))) continue;
            const double x0 = g.info.origin_x + mx * g.info.resolution;
            const double y0 = g.info.origin_y + my * g.info.resolution;
            best = std::min(best, slabEntry(pose.x, pose.y, std::cos(a), std::sin(a), x0, y0,
                                            x0 + g.info.resolution, y0 + g.info.resolution));
          }
        }
        expectRange(s.ranges[i], reported(best, def), i);
      }
    }
  }
}

TEST(Laser, AgreesWithAFineStepRayMarch) {
  constexpr double kStep = 1e-3;
  LaserDef def;
  def.range_min = 0.0;
  def.range_max = 6.0;
  std::size_t beams = 0;
  std::size_t within_step = 0;
  for (unsigned seed = 11; seed <= 13; ++seed) {
    const OccupancyGrid g = testing::randomGrid(60, 50, 0.1, 0.04, seed);
    const Laser laser(def, g);
    std::mt19937 rng(seed);
    for (int k = 0; k < 3; ++k) {
      const Pose2 pose = randomFreePose(g, rng);
      const LaserScan s = scanOf(laser, pose);
      for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        const double a = pose.theta + s.angleOf(i);
        double march = kInf;
        for (double t = 0.0; t <= def.range_max; t += kStep) {
          const int mx = g.info.worldToMapX(pose.x + t * std::cos(a));
          const int my = g.info.worldToMapY(pose.y + t * std::sin(a));
          if (!g.info.contains(mx, my)) break;
          if (isObstacleCell(g.at(mx, my))) {
            march = t;
            break;
          }
        }
        // A march sample inside an obstacle proves a return no later than it.
        if (std::isfinite(march)) {
          EXPECT_LE(s.ranges[i], march + kRangeTol) << "beam " << i;
        }
        ++beams;
        const double diff = std::abs(double{s.ranges[i]} - march);
        within_step += (std::isinf(march) && std::isinf(s.ranges[i])) || diff <= kStep + kRangeTol;
      }
    }
  }
  // The march can step over a corner the ray only clips: allow a few of those.
  EXPECT_GE(static_cast<double>(within_step), 0.995 * static_cast<double>(beams));
}

TEST(Laser, NoiseIsSeededAndZeroMean) {
  LaserDef def;
  def.noise_stddev = 0.01;
  def.noise_seed = 7;
  const Pose2 pose{3.0, 4.0, 0.3};
  const LaserScan exact = scanOf(Laser({}, room()), pose);
  const LaserScan a = scanOf(Laser(def, room()), pose);
  const LaserScan b = scanOf(Laser(def, room()), pose);
  EXPECT_EQ(a.ranges, b.ranges);
  def.noise_seed = 8;
  EXPECT_NE(scanOf(Laser(def, room()), pose).ranges, a.ranges);
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    const double e = double{a.ranges[i]} - double{exact.ranges[i]};
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(a.ranges.size());
  EXPECT_NEAR(sum / n, 0.0, 0.0015);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.0015);
}

TEST(Laser, LasersSharingOneGridScanAsOnesBuildingTheirOwn) {
  const auto grid = std::make_shared<const LaserGrid>(room());
  LaserDef narrow;
  narrow.beam_count = 9;
  for (const Pose2 pose : {Pose2{3.0, 4.0, 0.3}, Pose2{1.2, 0.7, -2.0}, Pose2{-1.0, 2.0, 0.0}}) {
    EXPECT_EQ(scanOf(Laser({}, grid), pose).ranges, scanOf(Laser({}, room()), pose).ranges);
    EXPECT_EQ(scanOf(Laser(narrow, grid), pose).ranges, scanOf(Laser(narrow, room()), pose).ranges);
  }
  EXPECT_THROW(Laser({}, std::shared_ptr<const LaserGrid>()), Error);
}

TEST(Laser, RejectsBadDefinitions) {
  LaserDef def;
  def.range_max = 0.05;
  EXPECT_THROW(Laser(def, room()), Error);
  def = {};
  def.beam_count = 0;
  EXPECT_THROW(Laser(def, room()), Error);
  def = {};
  def.noise_stddev = -1.0;
  EXPECT_THROW(Laser(def, room()), Error);
}

// On the real office map, against an exact brute force over the merged wall rectangles.
TEST(Laser, Office02MatchesBruteForceOverTheWallRectangles) {
  MRPB_REQUIRE_DATA(data);
  const OccupancyGrid g = loadMap(data / "maps/office02/map.yaml");
  const std::vector<CellRect> rects = mergeObstacleCells(g);
  const LaserDef def;
  const Laser laser(def, g);
  const double res = g.info.resolution;
  for (const Pose2& pose :
       {Pose2{-12.547, 8.542, 0.0}, Pose2{13.318, -9.619, 1.571}, Pose2{-12.625, -0.305, 0.0}}) {
    const LaserScan s = scanOf(laser, pose);
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      const double a = pose.theta + s.angleOf(i);
      double best = kInf;
      for (const CellRect& r : rects) {
        const double x0 = g.info.origin_x + r.x * res;
        const double y0 = g.info.origin_y + r.y * res;
        best = std::min(best, slabEntry(pose.x, pose.y, std::cos(a), std::sin(a), x0, y0,
                                        x0 + r.width * res, y0 + r.height * res));
      }
      expectRange(s.ranges[i], reported(best, def), i);
    }
  }
}

}  // namespace
}  // namespace mrpb
