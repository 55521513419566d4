#include <vector>

#include "mrpb/teb/band.hpp"

namespace mrpb::teb {

namespace {

// One pass over the intervals; returns whether a pose was inserted or removed.
bool resizeSweep(Band& band, double dt_ref, double dt_hysteresis, int min_samples,
                 int max_samples) {
  std::vector<Pose2>& poses = band.poses;
  std::vector<double>& dts = band.dts;
  bool modified = false;
  for (int i = 0; i < static_cast<int>(dts.size()); ++i) {
    const int intervals = static_cast<int>(dts.size());
    if (dts[i] > dt_ref + dt_hysteresis && intervals < max_samples) {
      if (dts[i] > 2.0 * dt_ref) {
        dts[i] *= 0.5;
        poses.insert(poses.begin() + i + 1, averagePose(poses[i], poses[i + 1]));
        dts.insert(dts.begin() + i + 1, dts[i]);
        --i;  // recheck the halved interval
        modified = true;
      } else {
        // Shifting time to the next interval is not a modification in TEB either.
        if (i < intervals - 1) dts[i + 1] += dts[i] - dt_ref;
        dts[i] = dt_ref;
      }
    } else if (dts[i] < dt_ref - dt_hysteresis && intervals > min_samples) {
      if (i < intervals - 1) {
        dts[i + 1] += dts[i];
        dts.erase(dts.begin() + i);
        poses.erase(poses.begin() + i + 1);
        --i;
      } else {
        dts[i - 1] += dts[i];
        dts.erase(dts.begin() + i);
        poses.erase(poses.begin() + i);
      }
      modified = true;
    }
  }
  return modified;
}

}  // namespace

void autoResize(Band& band, double dt_ref, double dt_hysteresis, int min_samples, int max_samples,
                bool fast_mode) {
  constexpr int kMaxSweeps = 100;  // TEB's guard against oscillation
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    if (!resizeSweep(band, dt_ref, dt_hysteresis, min_samples, max_samples) || fast_mode) break;
  }
}

}  // namespace mrpb::teb
