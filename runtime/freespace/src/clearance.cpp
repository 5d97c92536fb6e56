// Clearances by looking at every shape: of a point (signed) and of a whole
// path (its closest approach, exactly).
#include <cmath>
#include <limits>

#include "free_space_state.hpp"
#include "piece_distance.hpp"

namespace rumex::freespace {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Signed distance to the forbidden set: negative inside an obstacle or
// outside the fence.
double signed_distance(const FreeSpace::State& s, const Vec2& p) {
  double best = kInfinity;
  for (const Circle& c : s.shapes.circles)
    best = std::min(best, std::hypot(p.x() - c.centre.x_m, p.y() - c.centre.y_m) - c.radius_m);
  for (const auto& corners : s.polygons) {
    const double d = nearest_edge(p, corners).distance_m;
    best = std::min(best, inside_polygon(p, corners) ? -d : d);
  }
  if (!s.boundary.empty()) {
    const double d = nearest_edge(p, s.boundary).distance_m;
    best = std::min(best, inside_polygon(p, s.boundary) ? d : -d);
  }
  return best;
}

}  // namespace

double FreeSpace::clearance_m(Point p) const {
  return signed_distance(*state_, Vec2(p.x_m, p.y_m)) - state_->robot_radius_m;
}

double FreeSpace::clearance_m(const dubins::Path& path) const {
  const State& s = *state_;
  // A path that starts in a forbidden place is at distance 0 from it; one
  // that enters one later crosses an edge or a circle, at distance 0 too.
  if (signed_distance(s, Vec2(path.start.x_m, path.start.y_m)) <= 0.0) return -s.robot_radius_m;
  double best = kInfinity;
  dubins::Pose pose = path.start;
  for (const dubins::Piece& piece : path.pieces) {
    const PieceShape shape = make_piece_shape(pose, piece);
    for (const Item& item : s.items) {
      const double d = item.feature == Feature::kCircle
                           ? std::max(distance_piece_point(shape, item.a) - item.circle_radius_m, 0.0)
                           : distance_piece_segment(shape, item.a, item.b);
      best = std::min(best, d);
    }
    pose = dubins::advance(pose, piece.curvature_per_m, piece.length_m);
  }
  return best - s.robot_radius_m;
}

}  // namespace rumex::freespace
