// Points against segments and polygons.
#include "planar.hpp"

#include <cmath>
#include <limits>

namespace rumex::freespace {

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

namespace {

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double z = cross(b - a, c - a);
  return (z > 0.0) - (z < 0.0);
}

bool on_segment_box(const Vec2& p, const Vec2& a, const Vec2& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment_box(c, a, b)) || (o2 == 0 && on_segment_box(d, a, b)) ||
         (o3 == 0 && on_segment_box(a, c, d)) || (o4 == 0 && on_segment_box(b, c, d));
}

}  // namespace

double distance_segment_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  // Apart, the closest pair has an endpoint on one side.
  return std::min({distance_point_segment(a, c, d), distance_point_segment(b, c, d), distance_point_segment(c, a, b),
                   distance_point_segment(d, a, b)});
}

bool inside_polygon(const Vec2& p, const std::vector<Vec2>& corners) {
  bool inside = false;
  const std::size_t n = corners.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = corners[i];
    const Vec2& b = corners[j];
    // Half-open in y, so a ray through a corner counts it once.
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

NearestEdge nearest_edge(const Vec2& p, const std::vector<Vec2>& corners) {
  NearestEdge best{std::numeric_limits<double>::infinity(), 0};
  const std::size_t n = corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = distance_point_segment(p, corners[i], corners[(i + 1) % n]);
    if (d < best.distance_m) best = {d, i};
  }
  return best;
}

}  // namespace rumex::freespace
