// Straight or arc: the centre, radius and start angle of a Dubins piece.
#include "piece_shape.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rumex::freespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double fold_two_pi(double a) {
  const double r = std::fmod(a, kTwoPi);
  return r < 0.0 ? r + kTwoPi : r;
}

double fold_pi(double a) { return fold_two_pi(a + std::numbers::pi) - std::numbers::pi; }

Vec2 PieceShape::point_at(double s_m) const {
  if (!is_arc) return start + s_m * direction;
  const double phi = phi0_rad + turn_sign * s_m / radius_m;
  return centre + radius_m * Vec2(std::cos(phi), std::sin(phi));
}

bool PieceShape::on_arc(double phi_rad) const {
  return fold_two_pi(turn_sign * (phi_rad - phi0_rad)) <= sweep_rad();
}

Box PieceShape::box() const {
  Box b = Box::around(start, end);
  if (!is_arc) return b;
  // The circle's extreme points at angles 0, pi/2, pi, 3 pi/2, where the arc passes them.
  for (int quarter = 0; quarter < 4; ++quarter) {
    const double phi = quarter * std::numbers::pi / 2.0;
    if (on_arc(phi)) b.include(centre + radius_m * Vec2(std::cos(phi), std::sin(phi)));
  }
  return b;
}

PieceShape make_piece_shape(const dubins::Pose& from, const dubins::Piece& piece) {
  if (!std::isfinite(from.x_m) || !std::isfinite(from.y_m) || !std::isfinite(from.heading_rad))
    throw std::invalid_argument("free space: the pose a piece starts from is not finite");
  if (!std::isfinite(piece.curvature_per_m) || !std::isfinite(piece.length_m))
    throw std::invalid_argument("free space: a piece's curvature_per_m or length_m is not finite");
  if (piece.length_m < 0.0)
    throw std::invalid_argument("free space: a piece's length_m is negative: " + std::to_string(piece.length_m));
  const double turn = std::fabs(piece.curvature_per_m) * piece.length_m;
  if (turn > kTwoPi * (1.0 + 1e-9))
    throw std::invalid_argument("free space: a piece turns more than a full circle (" + std::to_string(turn) + " rad)");

  PieceShape shape;
  shape.length_m = piece.length_m;
  shape.start = {from.x_m, from.y_m};
  shape.direction = {std::cos(from.heading_rad), std::sin(from.heading_rad)};
  shape.is_arc = turn >= kStraightTurn_rad;
  if (!shape.is_arc) {
    shape.end = shape.start + piece.length_m * shape.direction;
    return shape;
  }
  shape.radius_m = 1.0 / std::fabs(piece.curvature_per_m);
  shape.turn_sign = piece.curvature_per_m > 0.0 ? 1.0 : -1.0;
  // The centre lies a radius to the left of the heading for a left turn, to the right for a right one.
  const Vec2 left(-shape.direction.y(), shape.direction.x());
  shape.centre = shape.start + shape.turn_sign * shape.radius_m * left;
  const Vec2 out = shape.start - shape.centre;
  shape.phi0_rad = std::atan2(out.y(), out.x());
  shape.end = shape.point_at(shape.length_m);
  return shape;
}

}  // namespace rumex::freespace
