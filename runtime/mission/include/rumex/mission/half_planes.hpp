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

  bool empty() const { return fence_.empty() && pieces_.empty(); }

  // Up to `slots` half-planes for a robot centred at `position`, from the
  // features within reach_m of it (metres), nearest first: for each fence
  // edge and each convex piece of a polygon obstacle, the line through its
  // point nearest to the robot, facing the robot; features whose nearest
  // point is the same (a corner) give one line. A piece's line holds the
  // whole piece on its far side, and the pieces make up the obstacle, so the
  // lines of the nearest pieces keep the robot out of the obstacle itself,
  // pockets of a non-convex one included (its convex hull would shut them);
  // a fence edge's line holds that edge. Writes into `out` (cleared).
  void nearest(Point position, double reach_m, std::size_t slots, std::vector<nmpc::HalfPlane>& out) const;

 private:
  struct Candidate {
    double distance_m;
    nmpc::HalfPlane plane;
    Point nearest;  // the feature's point nearest to the robot
  };
  std::vector<Point> fence_;                // corners, counter-clockwise
  // Convex pieces of the polygon obstacles, counter-clockwise: a convex
  // obstacle is one piece, a non-convex one its triangles (ear clipping).
  std::vector<std::vector<Point>> pieces_;
  mutable std::vector<Candidate> candidates_;  // scratch: no allocation per step once grown
};

}  // namespace rumex::mission
