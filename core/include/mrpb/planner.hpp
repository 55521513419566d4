// mrpb/planner.hpp — header-only C++ helper: turns C++ planner classes into the C ABI of
// planner.h with one macro. Plugins that use it still link nothing of mrpb.
//
// A planner class T provides:
//   static constexpr const char* kId, kName, kVersion, kSummary;
//   struct Params { ... };                        members with their defaults
//   static const mrpb::ParamSchema<Params>& schema();
//   T(const mrpb_robot& robot, const mrpb::Host& host);
//   void reset(std::uint64_t seed);
//   void setGlobalPath(const mrpb_path_view& path);
//   mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd);
//   Params params;                                public, set by the adapter before plan()
// and optionally:
//   static constexpr const char* kFeatures[] = {MRPB_FEATURE_..., nullptr};  descriptor.features
//   void onParamsChanged();                       after any set_param
//   std::span<const mrpb::Stat> stats() const;    fixed-length per-call statistics
//   mrpb::DebugGeometry& debugGeometry();         what plan() considered (MRPB_EXT_DEBUG_GEOMETRY);
//                                                 the adapter clears it before each plan()
// then, once per library:  MRPB_PLANNER_PLUGIN(T1, T2, ...)
//
// Exceptions thrown by T become MRPB_STATUS_ERROR with what() as last_error (mrpb::NoCommand
// becomes MRPB_STATUS_NO_COMMAND); none crosses the C boundary.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb {

// Thrown by plan() when no admissible command exists this period: the adapter returns
// MRPB_STATUS_NO_COMMAND with the message as last_error, and the host stops the robot.
class NoCommand : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One named per-call statistic for the MRPB_EXT_STATS extension.
struct Stat {
  const char* name;
  double value;
};

// What one plan() call considered, for MRPB_EXT_DEBUG_GEOMETRY: named items of points or
// polylines. Filling it costs only while the host has enabled it; check enabled() first.
class DebugGeometry {
 public:
  class Item {
   public:
    void add(double x, double y) { points_.push_back({x, y}); }
    void add(double x, double y, double stamp) {
      add(x, y);
      stamps_.push_back(stamp);
    }
    // Ends the current polyline; the next add() starts another.
    void endPart() {
      if (ends_.empty() || ends_.back() != points_.size())
        ends_.push_back(static_cast<std::uint32_t>(points_.size()));
    }

   private:
    friend class DebugGeometry;
    std::string name_;
    mrpb_geometry_kind kind_ = MRPB_GEOMETRY_POLYLINES;
    mrpb_geometry_style style_ = MRPB_STYLE_CANDIDATE;
    std::vector<mrpb_point2> points_;
    std::vector<std::uint32_t> ends_;
    std::vector<double> stamps_;
  };

  bool enabled() const { return enabled_; }
  void setEnabled(bool on) {
    enabled_ = on;
    clear();
  }
  void clear() {
    for (Item& i : items_) i.points_.clear(), i.ends_.clear(), i.stamps_.clear();
  }
  // The item called `name` (made on first use; keep names static and few).
  Item& item(const char* name, mrpb_geometry_kind kind, mrpb_geometry_style style) {
    for (Item& i : items_)
      if (i.name_ == name) return i;
    Item& i = items_.emplace_back();
    i.name_ = name;
    i.kind_ = kind;
    i.style_ = style;
    return i;
  }
  // The C view of the items that have points; valid until the next change.
  const mrpb_debug_geometry* view() {
    views_.clear();
    for (Item& i : items_) {
      if (i.points_.empty()) continue;
      i.endPart();
      const bool stamped = i.stamps_.size() == i.points_.size();
      views_.push_back({sizeof(mrpb_geometry_item), i.name_.c_str(),
                        static_cast<std::uint32_t>(i.kind_), static_cast<std::uint32_t>(i.style_),
                        static_cast<std::uint32_t>(i.points_.size()), i.points_.data(),
                        static_cast<std::uint32_t>(i.ends_.size()), i.ends_.data(),
                        stamped ? i.stamps_.data() : nullptr});
    }
    geometry_ = {sizeof(mrpb_debug_geometry), static_cast<std::uint32_t>(views_.size()),
                 views_.data()};
    return &geometry_;
  }

 private:
  bool enabled_ = false;
  std::vector<Item> items_;
  std::vector<mrpb_geometry_item> views_;
  mrpb_debug_geometry geometry_{sizeof(mrpb_debug_geometry), 0, nullptr};
};

// The host's services (its MRPB_HOST_EXT_* extensions), as a small C++ wrapper. Holds the host
// pointer, which planner.h keeps valid until destroy(); a Host of nullptr offers nothing.
class Host {
 public:
  explicit Host(const mrpb_host* host)
      : host_(host),
        log_(find<mrpb_host_log>(MRPB_HOST_EXT_LOG)),
        episode_(find<mrpb_host_episode>(MRPB_HOST_EXT_EPISODE)),
        clock_(find<mrpb_host_clock>(MRPB_HOST_EXT_CLOCK)) {
    if (log_ != nullptr && log_->log == nullptr) log_ = nullptr;
    if (episode_ != nullptr && episode_->current == nullptr) episode_ = nullptr;
    if (clock_ != nullptr && clock_->now == nullptr) clock_ = nullptr;
  }

  // A line tagged by the host with the episode's key; dropped when the host offers no log.
  void log(mrpb_log_level level, const std::string& message) const {
    if (log_ != nullptr) log_->log(host_, level, message.c_str());
  }
  // The current episode, or nullptr when the host does not say; valid until the next reset().
  const mrpb_episode_info* episode() const {
    if (episode_ == nullptr) return nullptr;
    const mrpb_episode_info* e = episode_->current(host_);
    return e != nullptr && e->struct_size >= sizeof(mrpb_episode_info) ? e : nullptr;
  }
  // Seconds on the host's monotonic clock, or nullopt without one. Commands that depend on it
  // make episodes machine-dependent (planner.h, MRPB_HOST_EXT_CLOCK).
  std::optional<double> now() const {
    if (clock_ == nullptr) return std::nullopt;
    return clock_->now(host_);
  }

 private:
  // The extension `id` if the host offers it at least at its ABI 1.0 size, else nullptr.
  template <class E>
  const E* find(const char* id) const {
    if (host_ == nullptr || host_->struct_size < sizeof(mrpb_host) ||
        host_->get_extension == nullptr)
      return nullptr;
    const auto* e = static_cast<const E*>(host_->get_extension(host_, id));
    return e != nullptr && e->struct_size >= sizeof(E) ? e : nullptr;
  }

  const mrpb_host* host_;
  const mrpb_host_log* log_;
  const mrpb_host_episode* episode_;
  const mrpb_host_clock* clock_;
};

// The declared parameters of a planner, bound to the members of its Params struct. Defaults are
// read from a default-constructed Params, so they are written once.
template <class P>
class ParamSchema {
 public:
  using Member = std::variant<bool P::*, int P::*, double P::*, std::string P::*>;
  struct Entry {
    const char* key;
    Member member;
    double min_value;
    double max_value;
    const char* unit;
    const char* help;
    std::vector<const char*> choices;
  };

  static Entry flag(const char* key, bool P::*m, const char* help) {
    return {key, m, 0.0, 1.0, "", help, {}};
  }
  static Entry integer(const char* key, int P::*m, int lo, int hi, const char* unit,
                       const char* help) {
    return {key, m, static_cast<double>(lo), static_cast<double>(hi), unit, help, {}};
  }
  static Entry real(const char* key, double P::*m, double lo, double hi, const char* unit,
                    const char* help) {
    return {key, m, lo, hi, unit, help, {}};
  }
  static Entry choice(const char* key, std::string P::*m, std::vector<const char*> choices,
                      const char* help) {
    return {key, m, 0.0, 0.0, "", help, std::move(choices)};
  }

  ParamSchema() = default;  // a planner without parameters
  // infos() points into the entries (their choice lists), so a copy would point into the
  // original: a schema is never copied. A move keeps every buffer where it is.
  ParamSchema(const ParamSchema&) = delete;
  ParamSchema& operator=(const ParamSchema&) = delete;
  ParamSchema(ParamSchema&&) noexcept = default;
  ParamSchema& operator=(ParamSchema&&) noexcept = default;
  ParamSchema(std::initializer_list<Entry> entries) : entries_(entries) {
    const P defaults{};
    infos_.reserve(entries_.size());
    for (const Entry& e : entries_) infos_.push_back(infoOf(e, defaults));
  }

  std::uint32_t count() const { return static_cast<std::uint32_t>(infos_.size()); }
  const mrpb_param_info* infos() const { return infos_.data(); }

  // Applies one value; on failure returns the status and explains it in `error`.
  mrpb_status apply(P& params, const char* key, const mrpb_param_value& value,
                    std::string& error) const {
    for (const Entry& e : entries_) {
      if (std::strcmp(e.key, key) == 0) return assign(e, params, value, error);
    }
    error = std::string("unknown parameter '") + key + "'";
    return MRPB_STATUS_UNKNOWN_PARAM;
  }

 private:
  static mrpb_param_info infoOf(const Entry& e, const P& defaults) {
    mrpb_param_info info{};
    info.struct_size = sizeof(mrpb_param_info);
    info.key = e.key;
    info.min_value = e.min_value;
    info.max_value = e.max_value;
    info.unit = e.unit;
    info.help = e.help;
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(defaults.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            info.kind = MRPB_PARAM_BOOL;
            info.default_value = (defaults.*member) ? 1.0 : 0.0;
          } else if constexpr (std::is_same_v<T, int>) {
            info.kind = MRPB_PARAM_INT;
            info.default_value = defaults.*member;
          } else if constexpr (std::is_same_v<T, double>) {
            info.kind = MRPB_PARAM_DOUBLE;
            info.default_value = defaults.*member;
          } else {
            info.kind = MRPB_PARAM_CHOICE;
            auto it = std::find_if(e.choices.begin(), e.choices.end(),
                                   [&](const char* c) { return defaults.*member == c; });
            info.default_value = static_cast<double>(it - e.choices.begin());
            info.choices = e.choices.data();
            info.choice_count = static_cast<std::uint32_t>(e.choices.size());
          }
        },
        e.member);
    return info;
  }

  static mrpb_status assign(const Entry& e, P& params, const mrpb_param_value& v,
                            std::string& error) {
    auto reject = [&](const std::string& why) {
      error = std::string("parameter '") + e.key + "': " + why;
      return MRPB_STATUS_INVALID_ARGUMENT;
    };
    return std::visit(
        [&](auto member) -> mrpb_status {
          using T = std::remove_cvref_t<decltype(params.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            if (v.kind != MRPB_PARAM_BOOL) return reject("expected a boolean");
            params.*member = v.boolean != 0;
          } else if constexpr (std::is_same_v<T, int>) {
            if (v.kind != MRPB_PARAM_INT) return reject("expected an integer");
            if (v.integer < e.min_value || v.integer > e.max_value) return reject("out of range");
            params.*member = static_cast<int>(v.integer);
          } else if constexpr (std::is_same_v<T, double>) {
            if (v.kind != MRPB_PARAM_DOUBLE) return reject("expected a real number");
            if (!(v.real >= e.min_value && v.real <= e.max_value)) return reject("out of range");
            params.*member = v.real;
          } else {
            if (v.kind != MRPB_PARAM_CHOICE || v.choice == nullptr)
              return reject("expected a choice");
            bool known = std::any_of(e.choices.begin(), e.choices.end(),
                                     [&](const char* c) { return std::strcmp(c, v.choice) == 0; });
            if (!known) return reject(std::string("'") + v.choice + "' is not one of its choices");
            params.*member = v.choice;
          }
          return MRPB_STATUS_OK;
        },
        e.member);
  }

  std::vector<Entry> entries_;
  std::vector<mrpb_param_info> infos_;
};

namespace detail {

template <class T>
struct Instance {
  Instance(const mrpb_robot& robot, const Host& host) : planner(robot, host) {}
  T planner;
  std::string error;
};

template <class T>
Instance<T>* self(mrpb_planner* p) {
  return reinterpret_cast<Instance<T>*>(p);
}

// Runs f, turning exceptions into MRPB_STATUS_ERROR with the message kept for last_error.
template <class T, class F>
mrpb_status guarded(mrpb_planner* p, F&& f) {
  Instance<T>* inst = self<T>(p);
  try {
    inst->error.clear();
    return f(inst->planner, inst->error);
  } catch (const NoCommand& e) {
    inst->error = e.what();
    return MRPB_STATUS_NO_COMMAND;
  } catch (const std::exception& e) {
    inst->error = e.what();
  } catch (...) {
    inst->error = "unknown C++ exception";
  }
  return MRPB_STATUS_ERROR;
}

template <class T>
concept HasStats = requires(const T& t) {
  { t.stats() } -> std::convertible_to<std::span<const Stat>>;
};

template <class T>
concept HasGeometry = requires(T& t) {
  { t.debugGeometry() } -> std::same_as<DebugGeometry&>;
};

// kFeatures: a NULL-terminated array of static strings (planner.h, descriptor.features).
template <class T>
concept HasFeatures = requires {
  { T::kFeatures[0] } -> std::convertible_to<const char*>;
};

template <class T>
const char* const* featuresOf() {
  if constexpr (HasFeatures<T>) {
    return T::kFeatures;
  } else {
    return nullptr;
  }
}

template <class T>
concept HasParamsHook = requires(T& t) {
  t.onParamsChanged();
};

template <class T>
const mrpb_stats_extension* statsExtension() {
  static const mrpb_stats_extension ext{
      sizeof(mrpb_stats_extension),
      [](mrpb_planner* p) -> std::uint32_t {
        return static_cast<std::uint32_t>(self<T>(p)->planner.stats().size());
      },
      [](mrpb_planner* p, std::uint32_t i, const char** name, double* value) {
        std::span<const Stat> s = self<T>(p)->planner.stats();
        *name = i < s.size() ? s[i].name : "";
        *value = i < s.size() ? s[i].value : 0.0;
      }};
  return &ext;
}

template <class T>
const mrpb_debug_geometry_extension* geometryExtension() {
  static const mrpb_debug_geometry_extension ext{
      sizeof(mrpb_debug_geometry_extension),
      [](mrpb_planner* p, std::int32_t on) {
        self<T>(p)->planner.debugGeometry().setEnabled(on != 0);
      },
      [](mrpb_planner* p) -> const mrpb_debug_geometry* {
        DebugGeometry& g = self<T>(p)->planner.debugGeometry();
        return g.enabled() ? g.view() : nullptr;
      }};
  return &ext;
}

}  // namespace detail

// The static descriptor of planner class T.
template <class T>
const mrpb_planner_descriptor* descriptorOf() {
  using detail::guarded;
  using detail::Instance;
  static const mrpb_planner_descriptor d{
      sizeof(mrpb_planner_descriptor),
      MRPB_PLANNER_ABI_MAJOR,
      MRPB_PLANNER_ABI_MINOR,
      T::kId,
      T::kName,
      T::kVersion,
      T::kSummary,
      T::schema().count(),
      T::schema().infos(),
      [](const mrpb_planner_descriptor*, const mrpb_robot* robot,
         const mrpb_host* host) -> mrpb_planner* {
        try {
          return reinterpret_cast<mrpb_planner*>(new Instance<T>(*robot, Host(host)));
        } catch (...) {
          return nullptr;
        }
      },
      [](mrpb_planner* p) { delete detail::self<T>(p); },
      [](mrpb_planner* p, const char* key, const mrpb_param_value* value) {
        return guarded<T>(p, [&](T& t, std::string& err) {
          mrpb_status s = T::schema().apply(t.params, key, *value, err);
          if constexpr (detail::HasParamsHook<T>) {
            if (s == MRPB_STATUS_OK) t.onParamsChanged();
          }
          return s;
        });
      },
      [](mrpb_planner* p, std::uint64_t seed) {
        return guarded<T>(p, [&](T& t, std::string&) {
          if constexpr (detail::HasGeometry<T>) t.debugGeometry().clear();
          t.reset(seed);
          return MRPB_STATUS_OK;
        });
      },
      [](mrpb_planner* p, const mrpb_path_view* path) {
        return guarded<T>(p, [&](T& t, std::string&) {
          t.setGlobalPath(*path);
          return MRPB_STATUS_OK;
        });
      },
      [](mrpb_planner* p, const mrpb_observation* obs, mrpb_command* cmd) {
        return guarded<T>(p, [&](T& t, std::string&) {
          if constexpr (detail::HasGeometry<T>) t.debugGeometry().clear();
          return t.plan(*obs, *cmd);
        });
      },
      [](mrpb_planner* p) -> const char* { return detail::self<T>(p)->error.c_str(); },
      [](mrpb_planner*, const char* id) -> const void* {
        if constexpr (detail::HasStats<T>) {
          if (std::strcmp(id, MRPB_EXT_STATS) == 0) return detail::statsExtension<T>();
        }
        if constexpr (detail::HasGeometry<T>) {
          if (std::strcmp(id, MRPB_EXT_DEBUG_GEOMETRY) == 0) return detail::geometryExtension<T>();
        }
        (void)id;
        return nullptr;
      },
      detail::featuresOf<T>()};
  return &d;
}

// The planner classes of one library, by index (the body of the entry function).
template <class... Ts>
const mrpb_planner_descriptor* descriptorAt(std::uint32_t index) {
  static const mrpb_planner_descriptor* const table[] = {descriptorOf<Ts>()...};
  return index < sizeof...(Ts) ? table[index] : nullptr;
}

}  // namespace mrpb

// Exports the library's entry function for the listed planner classes.
#define MRPB_PLANNER_PLUGIN(...)                                                   \
  extern "C" MRPB_PLUGIN_EXPORT const mrpb_planner_descriptor* MRPB_PLANNER_ENTRY( \
      uint32_t index) {                                                            \
    return ::mrpb::descriptorAt<__VA_ARGS__>(index);                               \
  }
