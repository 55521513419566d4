#include "mrpb/observation_log.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

constexpr char kMagic[8] = {'M', 'R', 'P', 'B', 'O', 'B', 'S', '1'};

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint32_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()),
               static_cast<std::streamsize>(v.size() * sizeof(T)));
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const std::filesystem::path& file) : in_(in), file_(file) {
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
  }
  template <class T>
  void pod(T& v) {
    if (!in_.read(reinterpret_cast<char*>(&v), sizeof(T))) truncated();
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint32_t n = 0;
    pod(n);
    // A length beyond what is left of the file is a corrupt or hostile file: refused before
    // anything of that length is allocated.
    const auto at = static_cast<std::uintmax_t>(in_.tellg());
    if (n > (1u << 28) || static_cast<std::uintmax_t>(n) * sizeof(T) > size_ - std::min(at, size_))
      throw Error(file_.string() + ": corrupt observation log (array of " + std::to_string(n) +
                  " beyond the end of the file)");
    v.resize(n);
    if (!in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
      truncated();
  }

 private:
  [[noreturn]] void truncated() { throw Error(file_.string() + ": truncated observation log"); }
  std::ifstream& in_;
  const std::filesystem::path& file_;
  std::uintmax_t size_ = 0;
};

}  // namespace

void ObservationLog::add(const CallView& call) {
  const mrpb_observation& o = call.observation;
  Record r;
  r.time = o.time;
  r.pose = o.pose;
  r.goal = o.goal;
  r.velocity = o.velocity;
  const mrpb_costmap_view& m = o.local_costmap;
  r.map_width = m.width, r.map_height = m.height, r.map_resolution = m.resolution;
  r.map_origin_x = m.origin_x, r.map_origin_y = m.origin_y;
  r.map.assign(m.data, m.data + static_cast<std::size_t>(m.width) * m.height);
  const mrpb_scan_view& s = o.scan;
  r.angle_min = s.angle_min, r.angle_increment = s.angle_increment;
  r.range_min = s.range_min, r.range_max = s.range_max, r.sensor_pose = s.sensor_pose;
  r.ranges.assign(s.ranges, s.ranges + s.count);
  r.path.assign(o.global_path.poses, o.global_path.poses + o.global_path.count);
  r.new_path.assign(call.new_global_path.begin(), call.new_global_path.end());
  r.moving.assign(o.moving_obstacles, o.moving_obstacles + o.moving_obstacle_count);
  records_.push_back(std::move(r));
}

mrpb_observation ObservationLog::observation(std::size_t i) const {
  const Record& r = records_.at(i);
  mrpb_observation o{};
  o.struct_size = sizeof(mrpb_observation);
  o.time = r.time;
  o.pose = r.pose;
  o.velocity = r.velocity;
  o.goal = r.goal;
  o.local_costmap = {sizeof(mrpb_costmap_view),
                     r.map_width,
                     r.map_height,
                     r.map_resolution,
                     r.map_origin_x,
                     r.map_origin_y,
                     r.map.data()};
  o.scan = {sizeof(mrpb_scan_view),
            static_cast<std::uint32_t>(r.ranges.size()),
            r.angle_min,
            r.angle_increment,
            r.range_min,
            r.range_max,
            r.sensor_pose,
            r.ranges.data()};
  o.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(r.path.size()),
                   r.path.empty() ? nullptr : r.path.data()};
  o.moving_obstacle_count = static_cast<std::uint32_t>(r.moving.size());
  o.moving_obstacles = r.moving.empty() ? nullptr : r.moving.data();
  return o;
}

std::span<const mrpb_pose2> ObservationLog::newGlobalPath(std::size_t i) const {
  return records_.at(i).new_path;
}

void ObservationLog::save(const std::filesystem::path& file) const {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    Writer w(out);
    out.write(kMagic, sizeof(kMagic));
    w.pod(robot_);
    w.pod(static_cast<std::uint32_t>(records_.size()));
    for (const Record& r : records_) {
      w.pod(r.time), w.pod(r.pose), w.pod(r.goal), w.pod(r.velocity);
      w.pod(r.map_width), w.pod(r.map_height), w.pod(r.map_resolution), w.pod(r.map_origin_x),
          w.pod(r.map_origin_y);
      w.vec(r.map);
      w.pod(r.angle_min), w.pod(r.angle_increment), w.pod(r.range_min), w.pod(r.range_max),
          w.pod(r.sensor_pose);
      w.vec(r.ranges), w.vec(r.path), w.vec(r.new_path), w.vec(r.moving);
    }
    if (!out) throw Error(tmp.string() + ": cannot write observation log");
  }
  std::filesystem::rename(tmp, file);
}

ObservationLog ObservationLog::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open observation log");
  char magic[8] = {};
  in.read(magic, sizeof(magic));
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
    throw Error(file.string() + ": not an mrpb observation log (expected magic MRPBOBS1)");
  Reader rd(in, file);
  ObservationLog log;
  rd.pod(log.robot_);
  std::uint32_t n = 0;
  rd.pod(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Record r;
    rd.pod(r.time), rd.pod(r.pose), rd.pod(r.goal), rd.pod(r.velocity);
    rd.pod(r.map_width), rd.pod(r.map_height), rd.pod(r.map_resolution), rd.pod(r.map_origin_x),
        rd.pod(r.map_origin_y);
    rd.vec(r.map);
    if (r.map.size() != static_cast<std::size_t>(r.map_width) * r.map_height)
      throw Error(file.string() + ": observation " + std::to_string(i) + ": costmap size mismatch");
    rd.pod(r.angle_min), rd.pod(r.angle_increment), rd.pod(r.range_min), rd.pod(r.range_max),
        rd.pod(r.sensor_pose);
    rd.vec(r.ranges), rd.vec(r.path), rd.vec(r.new_path), rd.vec(r.moving);
    log.records_.push_back(std::move(r));
  }
  return log;
}

}  // namespace mrpb
