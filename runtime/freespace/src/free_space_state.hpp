// What a FreeSpace builds once: the shapes as plane geometry, the items the
// queries test (fence edges, obstacle edges, circles) and the grids over them.
#pragma once

#include <cstdint>
#include <vector>

#include "grid_index.hpp"
#include "planar.hpp"
#include "rumex/freespace/free_space.hpp"

namespace rumex::freespace {

// One thing a robot disc can touch: a circle (a = centre) or an edge a-b.
struct Item {
  Feature feature;
  std::uint32_t index;  // fence edge index, or obstacle index
  Vec2 a, b;
  double circle_radius_m;  // circles only
  Box box;                 // grown by the robot radius (and the tolerance)
};

struct FreeSpace::State {
  FieldShapes shapes;
  double robot_radius_m = 0.0;
  // Closer than this to an item is contact (see kTouchTolerance_m).
  double contact_radius_m = 0.0;
  bool use_grid = true;

  std::vector<Vec2> boundary;               // empty without a fence
  std::vector<std::vector<Vec2>> polygons;  // obstacle corners
  std::vector<Box> polygon_boxes;           // exact, not grown
  std::vector<Item> items;
  GridIndex item_grid;     // over items[].box
  GridIndex polygon_grid;  // over polygon_boxes, for "is this point inside one"
};

// Throws std::invalid_argument naming the shape and the field at fault.
void check_inputs(const FieldShapes& shapes, double robot_radius_m, const IndexOptions& options);

}  // namespace rumex::freespace
