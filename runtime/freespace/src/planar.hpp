// Plane geometry shared by the exact tests: vectors, boxes, points against
// segments and polygons.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace rumex::freespace {

using Vec2 = Eigen::Vector2d;

// An axis-aligned box, metres; empty when x_min > x_max.
struct Box {
  double x_min, y_min, x_max, y_max;

  static Box around(const Vec2& a, const Vec2& b) {
    return {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
  }
  Box grown(double by_m) const { return {x_min - by_m, y_min - by_m, x_max + by_m, y_max + by_m}; }
  Box joined(const Box& o) const {
    return {std::min(x_min, o.x_min), std::min(y_min, o.y_min), std::max(x_max, o.x_max), std::max(y_max, o.y_max)};
  }
  void include(const Vec2& p) {
    x_min = std::min(x_min, p.x());
    y_min = std::min(y_min, p.y());
    x_max = std::max(x_max, p.x());
    y_max = std::max(y_max, p.y());
  }
  bool overlaps(const Box& o) const {
    return x_min <= o.x_max && o.x_min <= x_max && y_min <= o.y_max && o.y_min <= y_max;
  }
};

// z of the cross product: > 0 when b is counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b);

// 0 when the closed segments meet, else the distance of their closest points.
double distance_segment_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Crossing-number test (points on an edge may fall either way: their
// distance to the polygon is 0, which every caller treats as contact).
bool inside_polygon(const Vec2& p, const std::vector<Vec2>& corners);

// The smallest distance from p to an edge of the closed polygon, and that edge.
struct NearestEdge {
  double distance_m;
  std::size_t edge;
};
NearestEdge nearest_edge(const Vec2& p, const std::vector<Vec2>& corners);

}  // namespace rumex::freespace
