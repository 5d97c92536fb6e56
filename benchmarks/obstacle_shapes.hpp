// Obstacle shapes the benchmarks' synthetic fields are built from.
#pragma once

#include <cmath>
#include <numbers>

#include "rumex/freespace/shapes.hpp"

namespace rumex::bench {

inline freespace::Polygon rectangle(double x0, double y0, double x1, double y1) {
  return freespace::Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A polygon of `corners` points about (x, y), every other one pulled in to
// `inner` of the radius (1: convex; below 1: a star, not convex), the first
// at `turn_rad`.
inline freespace::Polygon star(double x, double y, double radius_m, int corners, double inner, double turn_rad) {
  freespace::Polygon p;
  for (int i = 0; i < corners; ++i) {
    const double a = turn_rad + 2.0 * std::numbers::pi * i / corners;
    const double r = (i % 2 == 1) ? inner * radius_m : radius_m;
    p.corners.push_back({x + r * std::cos(a), y + r * std::sin(a)});
  }
  return p;
}

}  // namespace rumex::bench
