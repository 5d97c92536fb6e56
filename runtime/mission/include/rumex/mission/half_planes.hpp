// The fence and the polygon obstacles as the controller's half-planes:
// linearised around the robot each step, nearest first.
#pragma once

#include <cstddef>
#include <vector>

#include "rumex/mission/field.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"

namespace rumex::mission {

class HalfPlaneSource {
 public:
  // Copies what it needs of `field`: its boundary and polygon obstacles
  // (circles stay circles, in the controller's circle slots).
  explicit HalfPlaneSource(const Field& field);

  bool empty() const { return fence_.empty() && hulls_.empty(); }

  // Up to `slots` half-planes for a robot centred at `position`, from the
  // features within reach_m of it (metres), nearest first: for each fence
  // edge and each polygon obstacle, the line through its point nearest to
  // the robot, facing the robot. For an obstacle the point is on its convex
  // hull, so the half-plane holds the whole obstacle on its far side; a
  // fence edge's half-plane holds that edge. Writes into `out` (cleared).
  void nearest(Point position, double reach_m, std::size_t slots, std::vector<nmpc::HalfPlane>& out) const;

 private:
  struct Candidate {
    double distance_m;
    nmpc::HalfPlane plane;
    Point nearest;  // the feature's point nearest to the robot
  };
  std::vector<Point> fence_;                // corners, counter-clockwise
  std::vector<std::vector<Point>> hulls_;   // of each polygon obstacle, counter-clockwise
  std::vector<std::vector<Point>> outlines_;  // the polygons themselves, for a robot inside a hull's pocket
  mutable std::vector<Candidate> candidates_;  // scratch: no allocation per step once grown
};

}  // namespace rumex::mission
