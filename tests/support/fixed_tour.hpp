// The ten-weed tour of the closed-loop tests and of nmpc_bench: straight
// stretches, a quarter turn, a tight half turn and a CCC loop.
#pragma once

#include <numbers>
#include <vector>

#include "rumex/dubins/dubins.hpp"

namespace rumex::test {

// The controller never turns tighter than r_min = 0.5 m (the paper's value).
// The tour is planned with 10 % margin: with the planner's radius equal to
// r_min, arcs sit exactly on the controller's curvature limit, and after any
// shortcut the robot cannot rejoin them; Ipopt then fails on nearly infeasible
// problems (measured: Maximum_Iterations_Exceeded, then
// Infeasible_Problem_Detected, inside the RLR loop of this tour).
inline constexpr double kTourRadius = 0.55;

// Ten weeds visited in order from the robot's start at the origin.
inline std::vector<dubins::Path> fixed_tour() {
  constexpr double pi = std::numbers::pi;
  const std::vector<dubins::Pose> poses = {
      {0.0, 0.0, 0.0},       // robot start
      {2.0, 0.0, 0.0},       // straight ahead
      {3.0, 1.0, pi / 2},    // a quarter turn of radius 1
      {2.0, 2.0, pi},        // a tight half turn
      {2.3, 2.0, 0.0},       // 0.3 m away, heading reversed: a CCC word
      {4.0, 3.0, 0.5},
      {5.0, 1.5, -pi / 2},
      {6.5, 1.0, 0.0},
      {7.0, 3.0, pi / 2},
      {5.5, 4.0, pi},
      {3.0, 4.5, pi},
  };
  std::vector<dubins::Path> tour;
  for (std::size_t i = 1; i < poses.size(); ++i)
    tour.push_back(dubins::shortest_path(poses[i - 1], poses[i], kTourRadius));
  return tour;
}

}  // namespace rumex::test
