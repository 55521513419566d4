// Two planners in one library through planner.hpp's one macro: `forward_cxx` drives straight
// and declares one parameter of each kind; `throwing_cxx` throws from plan(), which the adapter
// must turn into MRPB_STATUS_ERROR with the message.
#include <array>
#include <stdexcept>

#include "mrpb/planner.hpp"

namespace {

class Forward {
 public:
  static constexpr const char* kId = "forward_cxx";
  static constexpr const char* kName = "Forward (C++ test)";
  static constexpr const char* kVersion = "0.1.0";
  static constexpr const char* kSummary = "Drives straight ahead at a set speed.";
  struct Params {
    double speed = 0.3;
    int repeats = 2;
    bool reverse = false;
    std::string mode = "steady";
  };
  static const mrpb::ParamSchema<Params>& schema() {
    using S = mrpb::ParamSchema<Params>;
    static const S s{S::real("speed", &Params::speed, 0.0, 1.0, "m/s", "Forward speed."),
                     S::integer("repeats", &Params::repeats, 1, 10, "", "Unused count."),
                     S::flag("reverse", &Params::reverse, "Drive backwards."),
                     S::choice("mode", &Params::mode, {"steady", "pulsed"}, "Speed profile.")};
    return s;
  }
  Forward(const mrpb_robot&, const mrpb::Host&) {}
  void reset(std::uint64_t) { calls_ = 0; }
  void setGlobalPath(const mrpb_path_view&) {}
  mrpb_status plan(const mrpb_observation&, mrpb_command& cmd) {
    ++calls_;
    double v = (params.mode == "pulsed" && calls_ % 2 == 0) ? 0.0 : params.speed;
    cmd.velocity.vx = params.reverse ? -v : v;
    stats_[0].value = static_cast<double>(calls_);
    return MRPB_STATUS_OK;
  }
  std::span<const mrpb::Stat> stats() const { return stats_; }
  Params params;

 private:
  int calls_ = 0;
  std::array<mrpb::Stat, 1> stats_{{{"calls", 0.0}}};
};

class Throwing {
 public:
  static constexpr const char* kId = "throwing_cxx";
  static constexpr const char* kName = "Throwing (C++ test)";
  static constexpr const char* kVersion = "0.1.0";
  static constexpr const char* kSummary = "Throws from plan().";
  struct Params {};
  static const mrpb::ParamSchema<Params>& schema() {
    static const mrpb::ParamSchema<Params> s{};
    return s;
  }
  Throwing(const mrpb_robot&, const mrpb::Host&) {}
  void reset(std::uint64_t) {}
  void setGlobalPath(const mrpb_path_view&) {}
  mrpb_status plan(const mrpb_observation&, mrpb_command&) {
    throw std::runtime_error("solver exploded");
  }
  Params params;
};

}  // namespace

MRPB_PLANNER_PLUGIN(Forward, Throwing)
