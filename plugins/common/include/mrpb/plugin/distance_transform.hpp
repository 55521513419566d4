// The 1-D squared Euclidean distance transform of Felzenszwalb and Huttenlocher ("Distance
// Transforms of Sampled Functions", Theory of Computing 8(19), 2012): the host's metric
// clearance (d_o) and the planners' distance field both run it along their rows and columns.
// Header-only, as the host includes it too.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace mrpb::plugin {

// Keeps its work space across the lines of one 2-D transform.
class LowerEnvelope {
 public:
  // Samples at or above `far` mean "no obstacle"; a line without any other gives `far` everywhere
  // (the host passes +infinity, the planners' field a large finite value).
  explicit LowerEnvelope(double far) : far_(far) {}

  // d(q) = min_p (q - p)^2 + f(p), in cells^2. f and d have the same size and do not overlap.
  void transform(std::span<const double> f, std::span<double> d) {
    const int n = static_cast<int>(f.size());
    const int k = build(f);
    if (k < 0) {
      std::fill(d.begin(), d.end(), far_);
      return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
      while (z_[j + 1] < q) ++j;  // z_[k + 1] is +infinity, so j stops at k
      const double dq = q - v_[j];
      d[q] = dq * dq + f[v_[j]];
    }
  }

 private:
  // The lower envelope of the parabolas rooted at the samples below far: parabola v_[j] is lowest
  // on [z_[j], z_[j + 1]]. Returns the index of the last parabola, or -1 when there is none.
  int build(std::span<const double> f) {
    const int n = static_cast<int>(f.size());
    v_.resize(n);
    z_.resize(n + 1);
    auto intersect = [&](int q, int p) {
      return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
             (2.0 * q - 2.0 * p);
    };
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f[q] >= far_) continue;
      if (k < 0) {
        k = 0;
        v_[0] = q;
        z_[0] = -HUGE_VAL;
        z_[1] = HUGE_VAL;
        continue;
      }
      double s = intersect(q, v_[k]);
      // s is finite and z_[0] is -infinity, so k = 0 always keeps its parabola.
      while (s <= z_[k]) s = intersect(q, v_[--k]);
      ++k;
      v_[k] = q;
      z_[k] = s;
      z_[k + 1] = HUGE_VAL;
    }
    return k;
  }

  double far_;
  std::vector<int> v_;
  std::vector<double> z_;
};

}  // namespace mrpb::plugin
