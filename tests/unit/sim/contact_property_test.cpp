// The clearance the metrics report and the contacts Box2D reports describe the same geometry:
// on random pillar fields, a robot driven into obstacles is reported in contact exactly when
// its centre's surface distance falls to its radius, within Box2D's linear slop. Box2D tests
// contacts at the start of a step on the positions the last step produced (or during a step, at
// a time of impact), so a contact begins on the step after the one that brought the disc in.
#include <gtest/gtest.h>

#include <random>

#include "mrpb/surface_distance.hpp"
#include "mrpb/world.hpp"
#include "pillar_fields.hpp"

namespace mrpb {
namespace {

TEST(ContactProperty, ContactBeginsWhenTheSurfaceDistanceReachesTheRadius) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.6, 7.4), heading(-3.14159, 3.14159),
      speed(0.1, 0.55), turn(-0.6, 0.6);
  int contacts = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    WorldDef d;
    d.truth = testing::pillarField(seed);
    const SurfaceDistance surface(d.truth);
    const double r = d.robot.radius;
    do {
      d.start = {pos(rng), pos(rng), heading(rng)};
    } while (surface.distance({d.start.x, d.start.y}) < r + 0.02);
    World w(d);
    w.setCommand({speed(rng), turn(rng)});
    double before = surface.distance({d.start.x, d.start.y});
    for (int step = 0; step < 3000 && w.collisions().empty(); ++step) {
      w.step();
      const Pose2 p = w.robotPose();
      const double after = surface.distance({p.x, p.y});
      if (!w.collisions().empty()) {
        EXPECT_LE(std::min(before, after), r + kContactSlop) << "seed " << seed << " step " << step;
        ++contacts;
      } else {
        EXPECT_GT(before, r - kContactSlop)
            << "seed " << seed << " step " << step
            << ": the step started inside the radius and found no contact";
      }
      before = after;
    }
  }
  EXPECT_GE(contacts, 30) << "most drives must end against an obstacle";
}

}  // namespace
}  // namespace mrpb
