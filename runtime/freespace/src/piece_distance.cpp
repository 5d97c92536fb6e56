// Closest points between an arc and a point or segment. For an arc and a
// segment apart from each other the closest pair has an end of one of them,
// or is interior to both; then the line joining them is normal to the segment
// and radial to the arc, so the arc point is centre +- R n.
#include "piece_distance.hpp"

#include <cmath>

namespace rumex::freespace {
namespace {

double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// True iff the arc's circle meets the segment at a point on the arc.
bool arc_meets_segment(const PieceShape& arc, const Vec2& a, const Vec2& b) {
  // |a + t (b - a) - centre|^2 = R^2, t in [0, 1]
  const Vec2 ab = b - a, w = a - arc.centre;
  const double qa = ab.squaredNorm(), qb = ab.dot(w), qc = w.squaredNorm() - arc.radius_m * arc.radius_m;
  if (qa == 0.0) return qc == 0.0 && arc.on_arc(angle_of(w));
  const double discriminant = qb * qb - qa * qc;
  if (discriminant < 0.0) return false;
  const double root = std::sqrt(discriminant);
  for (double t : {(-qb - root) / qa, (-qb + root) / qa}) {
    if (t < 0.0 || t > 1.0) continue;
    if (arc.on_arc(angle_of(w + t * ab))) return true;
  }
  return false;
}

}  // namespace

double distance_piece_point(const PieceShape& piece, const Vec2& p) {
  if (!piece.is_arc) return distance_point_segment(p, piece.start, piece.end);
  const Vec2 w = p - piece.centre;
  const double d = w.norm();
  if (d > 0.0 && piece.on_arc(angle_of(w))) return std::fabs(d - piece.radius_m);
  if (d == 0.0) return piece.radius_m;
  return std::min((p - piece.start).norm(), (p - piece.end).norm());
}

double distance_piece_segment(const PieceShape& piece, const Vec2& a, const Vec2& b) {
  if (!piece.is_arc) return distance_segment_segment(piece.start, piece.end, a, b);
  if (arc_meets_segment(piece, a, b)) return 0.0;
  double best = std::min({distance_point_segment(piece.start, a, b), distance_point_segment(piece.end, a, b),
                          distance_piece_point(piece, a), distance_piece_point(piece, b)});
  const Vec2 ab = b - a;
  const double length = ab.norm();
  if (length == 0.0) return best;
  const Vec2 e = ab / length;
  const Vec2 n(-e.y(), e.x());
  for (double side : {1.0, -1.0}) {
    const Vec2 q = piece.centre + side * piece.radius_m * n;
    const double t = e.dot(q - a);
    if (t > 0.0 && t < length && piece.on_arc(angle_of(side * n))) best = std::min(best, std::fabs(n.dot(q - a)));
  }
  return best;
}

}  // namespace rumex::freespace
