// A critic scores every rollout of the batch and adds weight x score to the costs.
#pragma once

#include "mrpb/mppi/critic_data.hpp"

namespace mrpb::mppi {

class Critic {
 public:
  virtual ~Critic() = default;
  virtual void score(CriticData& data) const = 0;
};

}  // namespace mrpb::mppi
