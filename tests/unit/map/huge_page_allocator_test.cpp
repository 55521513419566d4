// HugePageAllocator: large arrays get mappings of their own on 2 MB boundaries, small ones come
// from the heap, and both hold and give back what they were asked for.
#include "mrpb/huge_page_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "mrpb/distance_field.hpp"
#include "mrpb/laser.hpp"

namespace mrpb {
namespace {

bool onHugePageBoundary(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % huge_pages::kHugePage == 0;
}

// The size of the mapping that starts at p, from /proc/self/maps; 0 when none starts there.
std::size_t mappingAt(const void* p) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  while (std::getline(maps, line)) {
    const std::size_t dash = line.find('-');
    const std::uintptr_t lo = std::stoull(line.substr(0, dash), nullptr, 16);
    const std::uintptr_t hi = std::stoull(line.substr(dash + 1), nullptr, 16);
    if (lo == at) return hi - lo;
  }
  return 0;
}

TEST(HugePageAllocator, LargeArraysStartOnAHugePageAndHoldTheirValues) {
  // 3 MB of doubles: a mapping of 4 MB, whole huge pages. (No other advised mapping is alive here
  // that the kernel could merge it with.)
  std::vector<double, HugePageAllocator<double>> v(3 << 17);
  EXPECT_TRUE(onHugePageBoundary(v.data()));
  EXPECT_EQ(mappingAt(v.data()), std::size_t{4} << 20);
  std::iota(v.begin(), v.end(), 0.0);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), static_cast<double>(v.size() - 1));
  // Growing moves them to a larger mapping and keeps them.
  v.resize(v.size() * 2, -1.0);
  EXPECT_TRUE(onHugePageBoundary(v.data()));
  EXPECT_EQ(v[(3 << 17) - 1], static_cast<double>((3 << 17) - 1));
  EXPECT_EQ(v.back(), -1.0);
}

TEST(HugePageAllocator, SmallArraysComeFromTheHeap) {
  HugePageAllocator<std::uint8_t> a;
  EXPECT_FALSE(a.mapped(1000));
  EXPECT_FALSE(a.mapped(huge_pages::kMappedFrom - 1));
  EXPECT_TRUE(a.mapped(huge_pages::kMappedFrom));
  std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> v(1000, 7);
  EXPECT_EQ(v[999], 7);
}

// Many large arrays made and freed in turn: each mapping goes back, so none of this grows the
// process (a leak would take 4 GB here).
TEST(HugePageAllocator, GivesEveryMappingBack) {
  HugePageAllocator<char> a;
  for (int i = 0; i < 1000; ++i) {
    char* p = a.allocate(std::size_t{4} << 20);
    p[0] = p[(std::size_t{4} << 20) - 1] = 1;
    a.deallocate(p, std::size_t{4} << 20);
  }
  SUCCEED();
}

TEST(HugePageAllocator, ImpossibleSizesThrow) {
  HugePageAllocator<double> a;
  EXPECT_THROW(a.allocate(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);
}

// The arrays a suite's workers share: a distance field and a laser grid over a map large enough.
TEST(HugePageAllocator, HoldsTheSceneArraysOfALargeMap) {
  OccupancyGrid map;
  map.info.width = map.info.height = 800;  // laser tables of 2.4 MB, a field of 4.9 MB
  map.info.resolution = 0.05;
  map.data.assign(map.info.size(), kOccupancyFree);
  map.at(300, 300) = kOccupancyOccupied;
  const DistanceField field(map);
  EXPECT_EQ(field.cellDistance(300, 300), 0.0);
  EXPECT_DOUBLE_EQ(field.cellDistance(303, 304), 0.25);
  const LaserGrid grid(map);
  EXPECT_TRUE(onHugePageBoundary(grid.freeSquares(0)));
  EXPECT_EQ(grid.freeSquares(0)[map.info.index(300, 300)], 0);
}

}  // namespace
}  // namespace mrpb
