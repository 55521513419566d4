#include "mrpb/mppi/savitzky_golay.hpp"

#include <algorithm>

namespace mrpb::mppi {

namespace {

// The quadratic 9-point Savitzky-Golay coefficients.
constexpr std::array<float, 9> kFilter = {-21.0f / 231, 14.0f / 231, 39.0f / 231,
                                          54.0f / 231,  59.0f / 231, 54.0f / 231,
                                          39.0f / 231,  14.0f / 231, -21.0f / 231};
constexpr int kMinSteps = 21;

void smoothAxis(Eigen::ArrayXf& seq, const std::array<float, 4>& history) {
  const int n = static_cast<int>(seq.size());
  const Eigen::ArrayXf in = seq;
  // Input k of the window around element i is element i + k - 4: the history before the
  // start, the last element repeated past the end.
  auto input = [&](int i) { return i < 0 ? history[4 + i] : in[std::min(i, n - 1)]; };
  for (int i = 0; i + 1 < n; ++i) {
    float sum = 0.0f;
    for (int k = 0; k < 9; ++k) sum += kFilter[k] * input(i + k - 4);
    seq[i] = sum;
  }
}

void advanceAxis(std::array<float, 4>& history, const Eigen::ArrayXf& seq, int executed) {
  for (int k = 0; k < executed; ++k) {
    std::rotate(history.begin(), history.begin() + 1, history.end());
    history[3] = seq[std::min<Eigen::Index>(k, seq.size() - 1)];
  }
}

}  // namespace

void smooth(ControlSequence& u, const ControlHistory& history) {
  if (u.vx.size() < kMinSteps) return;
  smoothAxis(u.vx, history.vx);
  smoothAxis(u.wz, history.wz);
}

void advanceHistory(ControlHistory& history, const ControlSequence& u, int executed) {
  advanceAxis(history.vx, u.vx, executed);
  advanceAxis(history.wz, u.wz, executed);
}

}  // namespace mrpb::mppi
