// What the robot's camera has seen of the field (beyond the paper): a grid
// of square cells over a region, each marked seen once its centre has been
// in view. An incomplete map may still hide weeds in the cells never seen;
// the exploration leg (mission::Exploration) drives to look at them.
//
//   mission::CoverageGrid grid(field.boundary, 0.5);
//   every sample: grid.see(robot_pose, camera);
//   grid.seen_fraction();  // 0.89: a tenth of the field never in view
#pragma once

#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::mission {

// A forward-looking camera over the tool: it sees what lies within range_m
// (metres, finite, >= 0) of the robot and within half field_of_view_rad
// (radians, 0 to 2 pi) either side of its heading.
struct Camera {
  double range_m = 3.0;
  double field_of_view_rad = 2.0 * std::numbers::pi / 3.0;
};

// Whether `p` is in view from `robot`, edges included (a point at exactly
// the range, or at exactly half the field of view, is seen).
bool in_view(const Camera& camera, const dubins::Pose& robot, const Point& p);

class CoverageGrid {
 public:
  // The cells of side cell_m (on a grid from the region's lowest corner)
  // whose centres lie inside `region`, a simple polygon (last point != first).
  // Throws std::invalid_argument for fewer than 3 corners, a non-finite
  // corner, a cell that is not a positive finite length, or a bounding box
  // of more than 10 million squares.
  CoverageGrid(const std::vector<Point>& region, double cell_m);

  // Marks every cell whose centre is in view from `robot`; a non-finite
  // pose sees nothing. Throws std::invalid_argument for a camera whose range
  // is not finite and >= 0, or whose field of view is negative or NaN.
  void see(const dubins::Pose& robot, const Camera& camera);

  int cells() const { return static_cast<int>(centres_.size()); }
  int unseen() const { return unseen_; }
  double seen_fraction() const { return cells() == 0 ? 1.0 : 1.0 - static_cast<double>(unseen_) / cells(); }
  // Whether the cell holding `p` was seen; false for a point outside the
  // region (there is no cell to have seen).
  bool seen(const Point& p) const;
  // The centre of the unseen cell nearest to `from` among those `wanted`
  // accepts (say, where the robot can stand; null: any), or nothing.
  std::optional<Point> nearest_unseen(const Point& from, const std::function<bool(const Point&)>& wanted) const;

 private:
  int cell_at(const Point& p) const;  // index into centres_, or -1

  double cell_m_ = 0.0;
  Point origin_;      // the grid's lowest corner
  int columns_ = 0, rows_ = 0;
  std::vector<int> index_;  // per grid square (row-major): its cell, or -1 outside the region
  std::vector<Point> centres_;
  std::vector<char> seen_;
  int unseen_ = 0;
};

}  // namespace rumex::mission
