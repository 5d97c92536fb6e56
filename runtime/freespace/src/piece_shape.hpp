// One Dubins piece driven from a pose, resolved into the form the exact tests
// need: a straight segment, or an arc of a known circle.
#pragma once

#include "planar.hpp"
#include "rumex/dubins/dubins.hpp"

namespace rumex::freespace {

struct PieceShape {
  bool is_arc = false;
  double length_m = 0.0;
  Vec2 start{0.0, 0.0}, end{0.0, 0.0};
  Vec2 direction{1.0, 0.0};  // straight: unit heading
  // Arc: position angle about `centre` is phi(s) = phi0_rad + turn_sign * s / radius_m.
  Vec2 centre{0.0, 0.0};
  double radius_m = 0.0;
  double phi0_rad = 0.0;
  double turn_sign = 1.0;  // +1 counter-clockwise (left), -1 clockwise (right)

  double sweep_rad() const { return length_m / radius_m; }
  Vec2 point_at(double s_m) const;
  // True iff position angle phi (any branch) lies on the arc.
  bool on_arc(double phi_rad) const;
  // The exact box: ends plus the extreme points of the circle the arc passes.
  Box box() const;
};

// Throws std::invalid_argument for a non-finite pose or piece, a negative
// length, or an arc turning more than a full circle. A piece turning less
// than kStraightTurn_rad over its length is taken as straight: there its
// sagitta (turn * length / 8) is below what an arc's centre 1/k away could
// represent in double precision.
PieceShape make_piece_shape(const dubins::Pose& from, const dubins::Piece& piece);

inline constexpr double kStraightTurn_rad = 1e-7;

// Angle folded into [0, 2 pi).
double fold_two_pi(double angle_rad);
// Angle folded into [-pi, pi).
double fold_pi(double angle_rad);

}  // namespace rumex::freespace
