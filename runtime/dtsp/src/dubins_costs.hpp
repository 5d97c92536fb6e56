// Dubins lengths between every (weed, heading) pair of different weeds: the
// generalized-TSP cost matrix of the coupled planner, computed on two threads.
#pragma once

#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

class DubinsCosts {
 public:
  DubinsCosts(const std::vector<Weed>& weeds, int headings, double turning_radius_m);

  int headings() const { return k_; }
  double heading_rad(int h) const;
  // From weed a with heading index ha to weed b with heading index hb.
  double operator()(int a, int ha, int b, int hb) const { return cost_[(a * k_ + ha) * nodes_ + b * k_ + hb]; }

 private:
  int k_;
  int nodes_;
  std::vector<double> cost_;  // [(n K)^2]
};

}  // namespace rumex::dtsp::detail
