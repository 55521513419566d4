// Per-call statistics (MRPB_EXT_STATS) addressed by name, so that no plugin indexes them by a
// bare number: an enum class E lists the slots and ends with kCount; the constructor takes
// their names and starting values in the same order (a count that differs does not compile).
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "mrpb/planner.hpp"

namespace mrpb::plugin {

template <class E>
class StatSlots {
 public:
  static constexpr std::size_t kCount = static_cast<std::size_t>(E::kCount);

  template <class... S>
  requires(sizeof...(S) == kCount) explicit StatSlots(S... initial)
      : initial_{Stat(initial)...}, stats_(initial_) {}

  double& operator[](E slot) { return stats_[index(slot)].value; }
  double operator[](E slot) const { return stats_[index(slot)].value; }
  // Every slot back to its starting value, as at construction.
  void reset() { stats_ = initial_; }
  // Copies `values` into the slots from `first` on, as far as both reach.
  void copyFrom(E first, std::span<const Stat> values) {
    for (std::size_t i = 0; i < values.size() && index(first) + i < kCount; ++i)
      stats_[index(first) + i].value = values[i].value;
  }
  std::span<const Stat> view() const { return stats_; }

 private:
  static constexpr std::size_t index(E slot) { return static_cast<std::size_t>(slot); }
  std::array<Stat, kCount> initial_;
  std::array<Stat, kCount> stats_;
};

}  // namespace mrpb::plugin
