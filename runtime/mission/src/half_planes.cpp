#include "rumex/mission/half_planes.hpp"

#include <algorithm>
#include <cmath>

#include "rumex/mission/geometry.hpp"

namespace rumex::mission {
namespace {

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

double signed_area(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    twice += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return twice / 2;
}

std::vector<Point> counter_clockwise(std::vector<Point> polygon) {
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

bool is_convex(const std::vector<Point>& ccw) {
  for (std::size_t i = 0; i < ccw.size(); ++i)
    if (cross(ccw[i], ccw[(i + 1) % ccw.size()], ccw[(i + 2) % ccw.size()]) < 0.0) return false;
  return true;
}

bool inside_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

// A simple counter-clockwise polygon as convex pieces whose union it is:
// itself when convex, else its triangles by ear clipping (O(n^2), a few
// dozen corners at most). A corner that is no ear for rounding's sake ends
// the clipping with what is left as one piece, which can only err on the
// safe side for the corners it still holds.
std::vector<std::vector<Point>> convex_pieces(std::vector<Point> ccw) {
  if (is_convex(ccw)) return {std::move(ccw)};
  std::vector<std::vector<Point>> pieces;
  while (ccw.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < ccw.size() && !clipped; ++i) {
      const Point& a = ccw[(i + ccw.size() - 1) % ccw.size()];
      const Point& b = ccw[i];
      const Point& c = ccw[(i + 1) % ccw.size()];
      if (cross(a, b, c) <= 0.0) continue;  // a reflex (or flat) corner is no ear
      bool empty = true;
      for (const Point& q : ccw)
        if (&q != &a && &q != &b && &q != &c && inside_triangle(q, a, b, c)) empty = false;
      if (!empty) continue;
      pieces.push_back({a, b, c});
      ccw.erase(ccw.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;
  }
  pieces.push_back(std::move(ccw));
  return pieces;
}

Point nearest_on_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length2 = dx * dx + dy * dy;
  const double t = length2 > 0.0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / length2, 0.0, 1.0) : 0.0;
  return {a.x_m + t * dx, a.y_m + t * dy};
}

// The half-plane through q facing p; `outward` is the free side's normal of
// edge a-b, used when p lies on the edge (no direction from q to p).
nmpc::HalfPlane facing(const Point& p, const Point& q, double outward_x, double outward_y, bool p_is_free) {
  double nx = p.x_m - q.x_m, ny = p.y_m - q.y_m;
  const double norm = std::hypot(nx, ny);
  if (norm < 1e-9) {
    nx = outward_x, ny = outward_y;
  } else {
    // A robot on the forbidden side (noise, or a start too close) is kept
    // to the free side, not pushed further in.
    const double sign = p_is_free ? 1.0 : -1.0;
    nx = sign * nx / norm, ny = sign * ny / norm;
  }
  return {nx, ny, nx * q.x_m + ny * q.y_m};
}

// The free side's unit normal of edge a-b of a counter-clockwise polygon:
// `inside` for a fence (the free side is the interior), else the exterior.
void edge_normal(const Point& a, const Point& b, bool inside, double& nx, double& ny) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length = std::max(std::hypot(dx, dy), 1e-12);
  nx = (inside ? -dy : dy) / length;
  ny = (inside ? dx : -dx) / length;
}

}  // namespace

HalfPlaneSource::HalfPlaneSource(const Field& field) {
  if (field.boundary.size() >= 3) fence_ = counter_clockwise(field.boundary);
  for (const Obstacle& o : field.obstacles) {
    if (o.outline.size() < 3) continue;
    for (std::vector<Point>& piece : convex_pieces(counter_clockwise(o.outline))) pieces_.push_back(std::move(piece));
  }
}

void HalfPlaneSource::nearest(Point p, double reach_m, std::size_t slots, std::vector<nmpc::HalfPlane>& out) const {
  candidates_.clear();
  // Features whose nearest point is the same (two edges' shared corner, two
  // pieces' shared corner) give one plane.
  const auto seen = [&](const Point& q) {
    return std::any_of(candidates_.begin(), candidates_.end(), [&](const Candidate& c) {
      return std::hypot(c.nearest.x_m - q.x_m, c.nearest.y_m - q.y_m) < 1e-9;
    });
  };
  if (!fence_.empty()) {
    const bool inside = inside_polygon(p, fence_);
    for (std::size_t i = 0; i < fence_.size(); ++i) {
      const Point& a = fence_[i];
      const Point& b = fence_[(i + 1) % fence_.size()];
      const Point q = nearest_on_segment(p, a, b);
      const double d = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
      if (d > reach_m) continue;
      if (seen(q)) continue;
      double nx, ny;
      edge_normal(a, b, true, nx, ny);
      candidates_.push_back({d, facing(p, q, nx, ny, inside), q});
    }
  }
  for (const std::vector<Point>& piece : pieces_) {
    const bool free = !inside_polygon(p, piece);
    double best_d = INFINITY;
    nmpc::HalfPlane best;
    Point best_q;
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Point& a = piece[i];
      const Point& b = piece[(i + 1) % piece.size()];
      const Point q = nearest_on_segment(p, a, b);
      const double d = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
      if (d >= best_d) continue;
      double nx, ny;
      edge_normal(a, b, false, nx, ny);
      best_d = d;
      best = facing(p, q, nx, ny, free);
      best_q = q;
    }
    if (best_d <= reach_m && !seen(best_q)) candidates_.push_back({best_d, best, best_q});
  }
  const std::size_t keep = std::min(slots, candidates_.size());
  std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(keep), candidates_.end(),
                    [](const Candidate& a, const Candidate& b) { return a.distance_m < b.distance_m; });
  out.clear();
  for (std::size_t i = 0; i < keep; ++i) out.push_back(candidates_[i].plane);
}

}  // namespace rumex::mission
