// Synthetic obstacle fields around a set of weeds, for the benchmarks that
// plan and drive among obstacles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "obstacle_shapes.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/freespace/shapes.hpp"

namespace rumex::bench {

// The fence 1.5 m outside the weeds' box with a notch cut into its north
// side; half the obstacles circles (0.2-1.5 m), a quarter convex polygons,
// a quarter stars, none within reach of a weed's robot disc. A field too
// crowded for `count` gets as many as 1000 tries per obstacle place.
inline freespace::FieldShapes obstacles_among(const std::vector<dtsp::Weed>& weeds, int count, std::uint64_t seed,
                                             double robot_radius_m = 0.3) {
  double x0 = weeds[0].x_m, x1 = x0, y0 = weeds[0].y_m, y1 = y0;
  for (const dtsp::Weed& w : weeds) {
    x0 = std::min(x0, w.x_m), x1 = std::max(x1, w.x_m);
    y0 = std::min(y0, w.y_m), y1 = std::max(y1, w.y_m);
  }
  x0 -= 1.5, y0 -= 1.5, x1 += 1.5, y1 += 1.5;
  const double mid = 0.5 * (x0 + x1);
  freespace::FieldShapes f;
  f.boundary = freespace::Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {mid + 1.0, y1}, {mid, y1 - 3.0}, {mid - 1.0, y1}, {x0, y1}}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(x0 + 1.0, x1 - 1.0), y(y0 + 1.0, y1 - 4.0), size(0.2, 1.5),
      turn(0.0, 2.0 * std::numbers::pi), inner(0.3, 0.7);
  std::uniform_int_distribution<int> corners(3, 8), points(3, 6);
  for (int i = 0, tries = 0; i < count && tries < 1000 * count; ++tries) {
    const double cx = x(rng), cy = y(rng), r = size(rng);
    bool clear = true;
    for (const dtsp::Weed& w : weeds) clear &= std::hypot(w.x_m - cx, w.y_m - cy) > r + robot_radius_m + 0.1;
    if (!clear) continue;
    if (i % 2 == 0) f.circles.push_back({{cx, cy}, r});
    else if (i % 4 == 1) f.polygons.push_back(star(cx, cy, r, corners(rng), 1.0, turn(rng)));
    else f.polygons.push_back(star(cx, cy, r, 2 * points(rng), inner(rng), turn(rng)));
    ++i;
  }
  return f;
}

}  // namespace rumex::bench
