// Building a FreeSpace: checked inputs become plane geometry, one item per
// edge and circle, and the grids over them.
#include "rumex/freespace/free_space.hpp"

#include <cmath>

#include "free_space_state.hpp"

namespace rumex::freespace {
namespace {

std::vector<Vec2> corners_of(const Polygon& polygon) {
  std::vector<Vec2> corners;
  corners.reserve(polygon.corners.size());
  for (const Point& p : polygon.corners) corners.emplace_back(p.x_m, p.y_m);
  return corners;
}

Box box_of(const std::vector<Vec2>& corners) {
  Box b = Box::around(corners.front(), corners.front());
  for (const Vec2& c : corners) b.include(c);
  return b;
}

void add_edges(Feature feature, const std::vector<Vec2>& corners, bool index_by_edge, std::uint32_t owner,
               double grow_m, std::vector<Item>& items) {
  const std::size_t n = corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = corners[i];
    const Vec2& b = corners[(i + 1) % n];
    items.push_back({feature, index_by_edge ? static_cast<std::uint32_t>(i) : owner, a, b, 0.0,
                     Box::around(a, b).grown(grow_m)});
  }
}

}  // namespace

const char* to_string(Feature feature) {
  switch (feature) {
    case Feature::kBoundary: return "boundary";
    case Feature::kCircle: return "circle obstacle";
    case Feature::kPolygon: return "polygon obstacle";
  }
  return "?";
}

FreeSpace::FreeSpace(FieldShapes shapes, double robot_radius_m, IndexOptions options) {
  check_inputs(shapes, robot_radius_m, options);
  auto state = std::make_shared<State>();
  state->robot_radius_m = robot_radius_m;
  // Shrunk by the tolerance, so that touching at exactly r is free; a point
  // robot keeps a positive radius, so that crossing an edge is still seen.
  state->contact_radius_m = robot_radius_m >= 2.0 * kTouchTolerance_m ? robot_radius_m - kTouchTolerance_m
                                                                       : 0.5 * kTouchTolerance_m;
  state->use_grid = options.use_grid;
  const double grow_m = std::max(robot_radius_m, state->contact_radius_m) + kTouchTolerance_m;

  if (shapes.boundary) {
    state->boundary = corners_of(*shapes.boundary);
    add_edges(Feature::kBoundary, state->boundary, true, 0, grow_m, state->items);
  }
  for (std::size_t i = 0; i < shapes.circles.size(); ++i) {
    const Circle& c = shapes.circles[i];
    const Vec2 centre(c.centre.x_m, c.centre.y_m);
    state->items.push_back({Feature::kCircle, static_cast<std::uint32_t>(i), centre, centre, c.radius_m,
                            Box::around(centre, centre).grown(c.radius_m + grow_m)});
  }
  for (std::size_t i = 0; i < shapes.polygons.size(); ++i) {
    state->polygons.push_back(corners_of(shapes.polygons[i]));
    state->polygon_boxes.push_back(box_of(state->polygons.back()));
    add_edges(Feature::kPolygon, state->polygons.back(), false, static_cast<std::uint32_t>(i), grow_m, state->items);
  }

  if (state->use_grid) {
    std::vector<Box> boxes;
    boxes.reserve(state->items.size());
    for (const Item& item : state->items) boxes.push_back(item.box);
    const State& s = *state;
    // A cell matters to an edge when some point of it is within the grown
    // radius of the edge: centre distance less the half diagonal.
    state->item_grid = GridIndex(boxes, options.cell_size_m, [&s, grow_m](std::uint32_t i, const Box& cell) {
      const Item& item = s.items[i];
      if (!item.box.overlaps(cell)) return false;
      if (item.feature == Feature::kCircle) return true;
      const Vec2 centre(0.5 * (cell.x_min + cell.x_max), 0.5 * (cell.y_min + cell.y_max));
      const double half_diagonal = 0.5 * std::hypot(cell.x_max - cell.x_min, cell.y_max - cell.y_min);
      return distance_point_segment(centre, item.a, item.b) <= half_diagonal + grow_m;
    });
    state->polygon_grid = GridIndex(state->polygon_boxes, 0.0, [&s](std::uint32_t i, const Box& cell) {
      return s.polygon_boxes[i].overlaps(cell);
    });
  }
  state->shapes = std::move(shapes);
  state_ = std::move(state);
}

double FreeSpace::robot_radius_m() const { return state_->robot_radius_m; }
const FieldShapes& FreeSpace::shapes() const { return state_->shapes; }

}  // namespace rumex::freespace
