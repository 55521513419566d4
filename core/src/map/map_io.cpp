#include "mrpb/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"
#include "pgm.hpp"

namespace mrpb {
namespace {

enum class MapMode { kTrinary, kScale, kRaw };

struct MapMetadata {
  std::filesystem::path image;
  double resolution = 0.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  bool negate = false;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
  MapMode mode = MapMode::kTrinary;
};

class MetadataReader {
 public:
  explicit MetadataReader(const std::filesystem::path& yaml) : path_(yaml) {
    try {
      root_ = YAML::LoadFile(yaml.string());
    } catch (const YAML::BadFile&) {
      throw Error(yaml.string() + ": cannot open the map YAML file");
    } catch (const YAML::Exception& e) {
      throw Error(yaml.string() + ": not valid YAML: " + e.what());
    }
    if (!root_.IsMap()) throw Error(yaml.string() + ": expected a YAML mapping of map fields");
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(path_.string() + ": field '" + field + "': " + what);
  }

  YAML::Node required(const std::string& field) const {
    YAML::Node node = root_[field];
    if (!node) throw Error(path_.string() + ": missing field '" + field + "'");
    return node;
  }

  template <class T>
  T scalar(const std::string& field, const YAML::Node& node, const char* expected) const {
    try {
      if (node.IsScalar()) return node.as<T>();
    } catch (const YAML::Exception&) {
    }
    fail(field, std::string("expected ") + expected);
  }

  double number(const std::string& field, const YAML::Node& node) const {
    const auto v = scalar<double>(field, node, "a number");
    if (!std::isfinite(v)) fail(field, "expected a finite number");
    return v;
  }

  double fraction(const std::string& field) const {
    const double v = number(field, required(field));
    if (v < 0.0 || v > 1.0) fail(field, "expected a number in [0, 1]");
    return v;
  }

  // map_server reads negate as an integer; YAML booleans are accepted too.
  bool negate() const {
    const YAML::Node node = required("negate");
    try {
      if (node.IsScalar()) return node.as<int>() != 0;
    } catch (const YAML::Exception&) {
    }
    return scalar<bool>("negate", node, "0, 1, true or false");
  }

  MapMode mode() const {
    const YAML::Node node = root_["mode"];
    if (!node) return MapMode::kTrinary;
    const auto name = scalar<std::string>("mode", node, "trinary, scale or raw");
    if (name == "trinary") return MapMode::kTrinary;
    if (name == "scale") return MapMode::kScale;
    if (name == "raw") return MapMode::kRaw;
    fail("mode", "expected trinary, scale or raw, found '" + name + "'");
  }

  void origin(MapMetadata& meta) const {
    const YAML::Node node = required("origin");
    if (!node.IsSequence() || node.size() != 3) fail("origin", "expected a list [x, y, yaw]");
    meta.origin_x = number("origin", node[0]);
    meta.origin_y = number("origin", node[1]);
    const double yaw = number("origin", node[2]);
    if (yaw != 0.0) fail("origin", "a non-zero yaw is not supported (grids are axis-aligned)");
  }

  std::filesystem::path image() const {
    const auto name = scalar<std::string>("image", required("image"), "a file name");
    if (name.empty()) fail("image", "expected a file name");
    const std::filesystem::path image(name);
    return image.is_absolute() ? image : path_.parent_path() / image;
  }

  MapMetadata read() const {
    MapMetadata meta;
    meta.image = image();
    meta.resolution = number("resolution", required("resolution"));
    if (!(meta.resolution > 0.0)) fail("resolution", "expected a positive number (m per cell)");
    origin(meta);
    meta.negate = negate();
    meta.occupied_thresh = fraction("occupied_thresh");
    meta.free_thresh = fraction("free_thresh");
    if (meta.free_thresh >= meta.occupied_thresh) {
      fail("free_thresh", "expected less than occupied_thresh");
    }
    meta.mode = mode();
    return meta;
  }

 private:
  std::filesystem::path path_;
  YAML::Node root_;
};

// map_server's pixel rule in integers of the image's own maxval, so that maxval 255 gives
// exactly map_server's occ = (255 - shade) / 255.
std::int8_t occupancyOf(int pixel, int maxval, const MapMetadata& meta) {
  const int shade = meta.negate ? maxval - pixel : pixel;
  if (meta.mode == MapMode::kRaw) {
    const long raw = std::lround(static_cast<double>(shade) * 255.0 / maxval);
    return static_cast<std::int8_t>(static_cast<std::uint8_t>(raw));
  }
  const double occ = static_cast<double>(maxval - shade) / maxval;
  if (occ > meta.occupied_thresh) return kOccupancyOccupied;
  if (occ < meta.free_thresh) return kOccupancyFree;
  if (meta.mode == MapMode::kTrinary) return kOccupancyUnknown;
  const double ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return static_cast<std::int8_t>(1 + static_cast<int>(98 * ratio));
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::uint8_t pixelOf(std::int8_t value, const SaveMapDef& def) {
  if (value >= 0 && value <= def.free_max) return 254;
  if (value >= def.occupied_min) return 0;
  return 205;
}

}  // namespace

OccupancyGrid loadMap(const std::filesystem::path& yaml) {
  const MapMetadata meta = MetadataReader(yaml).read();
  if (const auto problem = limits::regularFileProblem(meta.image)) {
    throw Error(yaml.string() + ": image file " + meta.image.string() + ": " + *problem);
  }
  const PgmImage img = readPgm(meta.image);
  limits::checkGridShape(img.width, img.height, meta.resolution, meta.origin_x, meta.origin_y,
                         yaml.string() + ": the map " + meta.image.filename().string());
  GridInfo info;
  info.width = img.width;
  info.height = img.height;
  info.resolution = meta.resolution;
  info.origin_x = meta.origin_x;
  info.origin_y = meta.origin_y;
  // Every pixel value's occupancy once (readPgm checked that none exceeds maxval), then a lookup
  // per pixel.
  std::vector<std::int8_t> occupancy(static_cast<std::size_t>(img.maxval) + 1);
  for (int v = 0; v <= img.maxval; ++v)
    occupancy[static_cast<std::size_t>(v)] = occupancyOf(v, img.maxval, meta);
  OccupancyGrid grid(info, kOccupancyUnknown);
  for (int row = 0; row < img.height; ++row) {
    const std::uint16_t* pixels = &img.pixels[static_cast<std::size_t>(row) * img.width];
    std::int8_t* out = &grid.at(0, img.height - 1 - row);
    for (int mx = 0; mx < img.width; ++mx) out[mx] = occupancy[pixels[mx]];
  }
  return grid;
}

void saveMap(const OccupancyGrid& map, const std::filesystem::path& yaml, const SaveMapDef& def) {
  const GridInfo& info = map.info;
  if (map.data.size() != info.size() || info.width <= 0 || info.height <= 0) {
    throw Error(yaml.string() + ": cannot save a map whose data does not match its size");
  }
  const std::string image = def.image.empty() ? yaml.stem().string() + ".pgm" : def.image;
  std::vector<std::uint8_t> pixels(info.size());
  for (int my = 0; my < info.height; ++my) {
    const std::size_t row = static_cast<std::size_t>(info.height - 1 - my) * info.width;
    for (int mx = 0; mx < info.width; ++mx) pixels[row + mx] = pixelOf(map.at(mx, my), def);
  }
  const std::string comment = "CREATOR: mrpb " + formatDouble(info.resolution) + " m/pix";
  writeFileAtomically(yaml.parent_path() / image,
                      encodePgm(info.width, info.height, pixels, comment));
  const std::string meta = "image: " + image + "\nresolution: " + formatDouble(info.resolution) +
                           "\norigin: [" + formatDouble(info.origin_x) + ", " +
                           formatDouble(info.origin_y) +
                           ", 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  writeFileAtomically(yaml, meta);
}

}  // namespace mrpb
