// Exact entry spans. A straight piece meets a half-plane in one interval (a
// linear root) and a disc in one (a quadratic's roots). An arc is a circle
// about `centre`, so both conditions become cos(phi - psi) > kappa for its
// position angle phi, which holds on (psi - alpha, psi + alpha) with
// alpha = acos(kappa) (the law of cosines for the disc).
#include "entry_spans.hpp"

#include <cmath>
#include <numbers>

namespace rumex::freespace {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Where cos(phi(s) - psi) > kappa along an arc.
Spans where_cos_above(const PieceShape& arc, double psi_rad, double kappa) {
  Spans spans;
  if (kappa >= 1.0) return spans;
  if (kappa <= -1.0) {
    spans.add(0.0, arc.length_m);
    return spans;
  }
  const double alpha = std::acos(kappa);
  // delta runs along the arc at 1/radius per metre; cos is even, so the
  // direction of turning only flips the sign of the offset.
  const double delta0 = fold_pi(arc.turn_sign * (arc.phi0_rad - psi_rad));  // [-pi, pi)
  const double delta_end = delta0 + arc.sweep_rad();
  // delta0 >= -pi > -2 pi + alpha, so window m = -1 never overlaps; the sweep
  // is at most 2 pi, so m = 2 starts past the end.
  for (int m = 0; m <= 2; ++m) {
    const double lo = m * kTwoPi - alpha, hi = m * kTwoPi + alpha;
    if (lo >= delta_end) break;
    const double begin = (std::max(lo, delta0) - delta0) * arc.radius_m;
    const double end = (std::min(hi, delta_end) - delta0) * arc.radius_m;
    spans.add(std::max(begin, 0.0), std::min(end, arc.length_m));
  }
  return spans;
}

}  // namespace

Spans intersect(const Spans& a, const Spans& b) {
  Spans out;
  int i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    out.add(std::max(a[i].begin_m, b[j].begin_m), std::min(a[i].end_m, b[j].end_m));
    if (a[i].end_m < b[j].end_m) ++i;
    else ++j;
  }
  return out;
}

Spans where_below(const PieceShape& piece, const Vec2& normal, double offset_m) {
  Spans spans;
  if (!piece.is_arc) {
    // g(s) = g0 + g1 s < 0
    const double g0 = normal.dot(piece.start) - offset_m;
    const double g1 = normal.dot(piece.direction);
    if (g1 == 0.0) {
      if (g0 < 0.0) spans.add(0.0, piece.length_m);
    } else if (g1 > 0.0) {
      spans.add(0.0, std::min(-g0 / g1, piece.length_m));
    } else {
      spans.add(std::max(-g0 / g1, 0.0), piece.length_m);
    }
    return spans;
  }
  // normal . (centre + R u(phi)) < offset  <=>  cos(phi - psi_n) < kappa  <=>  cos(phi - psi_n - pi) > -kappa
  const double kappa = (offset_m - normal.dot(piece.centre)) / piece.radius_m;
  const double psi = std::atan2(normal.y(), normal.x());
  return where_cos_above(piece, psi + std::numbers::pi, -kappa);
}

Spans where_inside_disc(const PieceShape& piece, const Vec2& centre, double radius_m) {
  Spans spans;
  if (radius_m <= 0.0) return spans;
  if (!piece.is_arc) {
    // |start + s u - c|^2 < rho^2  <=>  s^2 + 2 b s + c0 < 0
    const Vec2 w = piece.start - centre;
    const double b = piece.direction.dot(w);
    const double c0 = w.squaredNorm() - radius_m * radius_m;
    const double discriminant = b * b - c0;
    if (discriminant <= 0.0) return spans;  // missing it, or tangent: never inside the open disc
    const double root = std::sqrt(discriminant);
    spans.add(std::max(-b - root, 0.0), std::min(-b + root, piece.length_m));
    return spans;
  }
  // Law of cosines about the arc's centre: |p - c|^2 = R^2 + D^2 - 2 R D cos(phi - phi_c).
  const Vec2 to_c = centre - piece.centre;
  const double d = to_c.norm();
  const double r = piece.radius_m;
  if (d == 0.0) {
    if (r < radius_m) spans.add(0.0, piece.length_m);
    return spans;
  }
  const double kappa = (r * r + d * d - radius_m * radius_m) / (2.0 * r * d);
  return where_cos_above(piece, std::atan2(to_c.y(), to_c.x()), kappa);
}

double first_entry_disc(const PieceShape& piece, const Vec2& centre, double radius_m) {
  return where_inside_disc(piece, centre, radius_m).first_begin_m();
}

double first_entry_capsule(const PieceShape& piece, const Vec2& a, const Vec2& b, double radius_m) {
  if (radius_m <= 0.0) return Spans::kNever;
  double first = std::min(first_entry_disc(piece, a, radius_m), first_entry_disc(piece, b, radius_m));
  const Vec2 ab = b - a;
  const double length = ab.norm();
  if (length == 0.0) return first;
  // The open rectangle |n.(p - a)| < radius, 0 < e.(p - a) < length, as four half-planes.
  const Vec2 e = ab / length;
  const Vec2 n(-e.y(), e.x());
  Spans inside = where_below(piece, n, n.dot(a) + radius_m);
  if (inside.size() == 0) return first;
  inside = intersect(inside, where_below(piece, -n, -n.dot(a) + radius_m));
  if (inside.size() == 0) return first;
  inside = intersect(inside, where_below(piece, -e, -e.dot(a)));
  if (inside.size() == 0) return first;
  inside = intersect(inside, where_below(piece, e, e.dot(b)));
  return std::min(first, inside.first_begin_m());
}

}  // namespace rumex::freespace
