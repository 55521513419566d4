#include "mrpb/map_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "mrpb/error.hpp"
#include "mrpb_test_data.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("mrpb_map_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

  fs::path write(const std::string& name, const std::string& contents) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

std::string yamlText(const std::string& extra = "", const std::string& image = "map.pgm") {
  return "image: " + image +
         "\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
         extra;
}

// 3 x 2 image; the top row is 0 254 205, the bottom row 255 128 100.
const std::string kPlainImage = "P2\n# a comment\n3 2\n255\n0 254 205\n255 128 100\n";

std::string loadError(const fs::path& yaml) {
  try {
    loadMap(yaml);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading " << yaml << " did not throw";
  return "";
}

TEST(LoadMap, PlainPgmTrinaryPutsImageTopAtLargestY) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  const OccupancyGrid g = loadMap(dir.write("map.yaml", yamlText()));
  EXPECT_EQ(g.info.width, 3);
  EXPECT_EQ(g.info.height, 2);
  EXPECT_DOUBLE_EQ(g.info.resolution, 0.5);
  EXPECT_DOUBLE_EQ(g.info.origin_x, 1.0);
  EXPECT_DOUBLE_EQ(g.info.origin_y, -2.0);
  // Image row 0 is map row 1. occ(128) = 127/255 = 0.498 and occ(100) = 0.608: unknown.
  EXPECT_EQ(g.at(0, 1), 100);
  EXPECT_EQ(g.at(1, 1), 0);
  EXPECT_EQ(g.at(2, 1), -1);
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_EQ(g.at(1, 0), -1);
  EXPECT_EQ(g.at(2, 0), -1);
}

TEST(LoadMap, NegateSwapsDarkAndLight) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  const OccupancyGrid g = loadMap(
      dir.write("map.yaml", yamlText("negate: 1\n").replace(yamlText().find("negate: 0"), 9, "")));
  // occ = p / 255: 0 -> 0 free, 254 -> 0.996 occupied, 205 -> 0.804 occupied, 128 -> 0.502
  // unknown, 100 -> 0.392 unknown.
  EXPECT_EQ(g.at(0, 1), 0);
  EXPECT_EQ(g.at(1, 1), 100);
  EXPECT_EQ(g.at(2, 1), 100);
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), -1);
  EXPECT_EQ(g.at(2, 0), -1);
}

TEST(LoadMap, ScaleModeInterpolatesBetweenThresholds) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  const OccupancyGrid g = loadMap(dir.write("map.yaml", yamlText("mode: scale\n")));
  // 128: occ = 127/255, ratio = (0.498039 - 0.196) / 0.454 = 0.66528, 1 + 98 * ratio = 66.2.
  EXPECT_EQ(g.at(1, 0), 66);
  // 100: occ = 155/255, ratio = 0.90714, 1 + 88.9 = 89.9 -> 89.
  EXPECT_EQ(g.at(2, 0), 89);
  // 205: occ = 50/255 = 0.196078 > 0.196: ratio 0.000173 -> 1.
  EXPECT_EQ(g.at(2, 1), 1);
  EXPECT_EQ(g.at(0, 1), 100);
  EXPECT_EQ(g.at(1, 1), 0);
}

TEST(LoadMap, RawModeKeepsPixelValues) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  const OccupancyGrid g = loadMap(dir.write("map.yaml", yamlText("mode: raw\n")));
  EXPECT_EQ(g.at(0, 1), 0);
  EXPECT_EQ(g.at(1, 1), static_cast<std::int8_t>(254));
  EXPECT_EQ(g.at(0, 0), -1);  // 255 wraps in int8, as in map_server
  EXPECT_EQ(g.at(1, 0), static_cast<std::int8_t>(128));
  EXPECT_EQ(g.at(2, 0), 100);
}

TEST(LoadMap, MaxvalOtherThan255IsNormalised) {
  TempDir dir;
  // maxval 15: 0 -> occupied, 15 -> free, 12 -> occ 0.2 unknown, 13 -> occ 0.133 free.
  dir.write("map.pgm", "P2 4 1 15 0 15 12 13");
  const OccupancyGrid g = loadMap(dir.write("map.yaml", yamlText()));
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), 0);
  EXPECT_EQ(g.at(2, 0), -1);
  EXPECT_EQ(g.at(3, 0), 0);
}

TEST(LoadMap, BinarySixteenBitPgm) {
  TempDir dir;
  // maxval 1000, big-endian samples 0, 1000, 500.
  dir.write("map.pgm", std::string("P5\n3 1\n1000\n\x00\x00\x03\xe8\x01\xf4", 18));
  const OccupancyGrid g = loadMap(dir.write("map.yaml", yamlText()));
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), 0);
  EXPECT_EQ(g.at(2, 0), -1);
}

TEST(LoadMap, ImagePathIsRelativeToTheYaml) {
  TempDir dir;
  fs::create_directories(dir.path() / "sub" / "img");
  dir.write("sub/img/a.pgm", "P2 1 1 255 0");
  const OccupancyGrid g = loadMap(dir.write("sub/m.yaml", yamlText("", "img/a.pgm")));
  EXPECT_EQ(g.at(0, 0), 100);
}

TEST(SaveMap, RoundTripKeepsValuesAndGeometry) {
  TempDir dir;
  GridInfo info;
  info.width = 5;
  info.height = 3;
  info.resolution = 0.1 + 1e-12;
  info.origin_x = -19.123456789012345;
  info.origin_y = 3.3;
  OccupancyGrid map(info, kOccupancyFree);
  map.at(0, 0) = kOccupancyOccupied;
  map.at(4, 2) = kOccupancyUnknown;
  map.at(2, 1) = kOccupancyOccupied;
  saveMap(map, dir.path() / "out.yaml");
  EXPECT_TRUE(fs::exists(dir.path() / "out.pgm"));
  const OccupancyGrid back = loadMap(dir.path() / "out.yaml");
  EXPECT_EQ(back.info.width, 5);
  EXPECT_EQ(back.info.height, 3);
  EXPECT_EQ(back.info.resolution, info.resolution);
  EXPECT_EQ(back.info.origin_x, info.origin_x);
  EXPECT_EQ(back.info.origin_y, info.origin_y);
  EXPECT_EQ(back.data, map.data);
  // Only the two result files remain: the temporaries were renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(SaveMap, UsesMapSaverThresholds) {
  TempDir dir;
  GridInfo info;
  info.width = 4;
  info.height = 1;
  OccupancyGrid map(info, 0);
  map.data = {25, 26, 64, 65};
  saveMap(map, dir.path() / "m.yaml", {.image = "pixels.pgm"});
  const OccupancyGrid back = loadMap(dir.path() / "m.yaml");
  EXPECT_EQ(back.data, (std::vector<std::int8_t>{0, -1, -1, 100}));
}

TEST(LoadMapErrors, MissingImage) {
  TempDir dir;
  const std::string msg = loadError(dir.write("map.yaml", yamlText()));
  EXPECT_THAT(msg, HasSubstr("map.yaml"));
  EXPECT_THAT(msg, HasSubstr("map.pgm"));
  EXPECT_THAT(msg, HasSubstr("not found"));
}

TEST(LoadMapErrors, ImageNameTheSystemRefuses) {
  TempDir dir;
  const std::string msg = loadError(dir.write("map.yaml", yamlText("", std::string(300, 'p'))));
  EXPECT_THAT(msg, HasSubstr("map.yaml: image file"));
  EXPECT_THAT(msg, HasSubstr("File name too long"));
}

TEST(LoadMapErrors, MissingYamlFile) {
  TempDir dir;
  EXPECT_THAT(loadError(dir.path() / "nope.yaml"), HasSubstr("nope.yaml: cannot open"));
}

TEST(LoadMapErrors, MissingFieldIsNamed) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  for (const std::string field :
       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    std::string text = yamlText();
    const std::size_t at = text.find(field + ":");
    text.erase(at, text.find('\n', at) - at + 1);
    const std::string msg = loadError(dir.write("map.yaml", text));
    EXPECT_THAT(msg, HasSubstr("missing field '" + field + "'")) << field;
    EXPECT_THAT(msg, HasSubstr("map.yaml")) << field;
  }
}

TEST(LoadMapErrors, BadFieldIsNamed) {
  TempDir dir;
  dir.write("map.pgm", kPlainImage);
  const std::pair<std::string, std::string> cases[] = {
      {"resolution: abc", "'resolution'"},
      {"resolution: -1", "'resolution'"},
      {"origin: [1, 2]", "'origin'"},
      {"origin: [1, x, 0]", "'origin'"},
      {"origin: [0, 0, 0.5]", "'origin'"},
      {"negate: maybe", "'negate'"},
      {"occupied_thresh: 1.5", "'occupied_thresh'"},
      {"free_thresh: 0.9", "'free_thresh'"},
      {"mode: fancy", "'mode'"},
  };
  for (const auto& [line, field] : cases) {
    std::string text = yamlText("mode: trinary\n");
    const std::string key = line.substr(0, line.find(':') + 1);
    const std::size_t at = text.find(key);
    text.replace(at, text.find('\n', at) - at, line);
    const std::string msg = loadError(dir.write("map.yaml", text));
    EXPECT_THAT(msg, HasSubstr("field " + field)) << line;
  }
}

TEST(LoadMapErrors, NotYaml) {
  TempDir dir;
  EXPECT_THAT(loadError(dir.write("map.yaml", "image: [unclosed\n")), HasSubstr("not valid YAML"));
  EXPECT_THAT(loadError(dir.write("map.yaml", "- a\n- b\n")), HasSubstr("expected a YAML mapping"));
}

TEST(LoadMapErrors, BadPgm) {
  TempDir dir;
  const fs::path yaml = dir.write("map.yaml", yamlText());
  const std::pair<std::string, std::string> cases[] = {
      {"P6\n1 1\n255\n\x01\x02\x03", "bad PGM magic"},
      {"P5\nx 1\n255\n\x01", "expected a number for the width"},
      {"P5\n2 2\n", "missing the maxval"},
      {"P5\n2 2\n0\n\x01\x01\x01\x01", "bad PGM maxval 0"},
      {"P5\n2 2\n70000\n", "bad PGM maxval 70000"},
      {"P5\n0 2\n255\n", "bad PGM width 0"},
      {"P5\n2 2\n255\n\x01\x02\x03", "truncated PGM pixel data: expected 4 bytes, found 3"},
      {"P5\n2 1\n1000\n\x01\x02\x03", "truncated PGM pixel data: expected 4 bytes, found 3"},
      {"P2\n2 2\n255\n1 2 3", "truncated PGM pixel data: expected 4 values, found 3"},
      {"P2\n2 1\n10\n1 11", "pixel 1 is 11, above maxval 10"},
      {"P5\n1 1\n255", "one whitespace character after maxval"},
  };
  for (const auto& [image, expected] : cases) {
    dir.write("map.pgm", image);
    const std::string msg = loadError(yaml);
    EXPECT_THAT(msg, HasSubstr("map.pgm: ")) << expected;
    EXPECT_THAT(msg, HasSubstr(expected));
  }
}

struct MrpbMap {
  const char* dir;
  int size;
  double resolution;
  double origin_x;
  double origin_y;
};

TEST(LoadMap, EveryMrpbMapLoadsWithItsGeometry) {
  MRPB_REQUIRE_DATA(data);
  const MrpbMap maps[] = {
      {"maps/empty_world", 0, 0.05, -2, -5},
      {"maps/maze", 600, 0.05, -15, -15},
      {"maps/narrow_graph", 280, 0.05, -7, -7},
      {"maps/office01add", 280, 0.05, -7, -7},
      {"maps/office02", 600, 0.05, -15, -15},
      {"maps/office02_partially_unknown", 600, 0.05, -15, -15},
      {"maps/room02", 360, 0.05, -9, -9},
      {"maps/shopping_mall", 760, 0.05, -19, -19},
      {"maps/shopping_mall_partially_unknown", 760, 0.05, -19, -19},
      {"maps/track", 480, 0.05, -12, -12},
      {"map10cm/maze", 380, 0.1, -19, -19},
      {"map10cm/narrow_graph", 380, 0.1, -19, -19},
      {"map10cm/office01add", 380, 0.1, -19, -19},
      {"map10cm/office02", 380, 0.1, -19, -19},
      {"map10cm/office02_partially_unknown", 380, 0.1, -19, -19},
      {"map10cm/room02", 380, 0.1, -19, -19},
      {"map10cm/shopping_mall", 380, 0.1, -19, -19},
      {"map10cm/shopping_mall_partially_unknown", 380, 0.1, -19, -19},
      {"map10cm/track", 380, 0.1, -19, -19},
  };
  for (const MrpbMap& m : maps) {
    const OccupancyGrid g = loadMap(data / m.dir / "map.yaml");
    EXPECT_EQ(g.info.width, m.size == 0 ? 80 : m.size) << m.dir;
    EXPECT_EQ(g.info.height, m.size == 0 ? 300 : m.size) << m.dir;
    EXPECT_DOUBLE_EQ(g.info.resolution, m.resolution) << m.dir;
    EXPECT_DOUBLE_EQ(g.info.origin_x, m.origin_x) << m.dir;
    EXPECT_DOUBLE_EQ(g.info.origin_y, m.origin_y) << m.dir;
    ASSERT_EQ(g.data.size(), g.info.size()) << m.dir;
    int occupied = 0;
    for (const std::int8_t v : g.data) {
      EXPECT_TRUE(v == -1 || v == 0 || v == 100) << m.dir;
      occupied += v == 100;
    }
    EXPECT_GT(occupied, 0) << m.dir;
  }
}

TEST(LoadMap, Office02CountsMatchItsPixels) {
  MRPB_REQUIRE_DATA(data);
  // Pixel histogram of maps/office02/map.pgm: 254 x 214370, 205 x 133985, 0 x 11645, and one
  // trailing newline byte after the raster.
  const OccupancyGrid g = loadMap(data / "maps/office02/map.yaml");
  EXPECT_EQ(std::count(g.data.begin(), g.data.end(), 0), 214370);
  EXPECT_EQ(std::count(g.data.begin(), g.data.end(), -1), 133985);
  EXPECT_EQ(std::count(g.data.begin(), g.data.end(), 100), 11645);
}

}  // namespace
}  // namespace mrpb
