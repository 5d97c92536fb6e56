// The artificial reference p(s): the pose at fraction s of one Dubins segment,
// in closed form. A segment is a start pose and three pieces (curvature,
// length); a straight piece is an arc of curvature 0, so one chord formula
// serves all six words, and `select` picks the piece s falls in.
//
// The paper samples the segment every 5 cm and interpolates linearly, which
// makes p(s) piecewise linear: its curvature vanishes from the Hessian and its
// derivative jumps at every sample. This p(s) is exact, smooth within each
// piece, and needs 9 parameters instead of hundreds.
#pragma once

#include <array>

#include "rumex/gen/expr.hpp"

namespace rumex::models {

// Parameters of one segment, in this order: start x, y, heading, then
// (curvature, length) of pieces 1, 2 and 3 — the fields of dubins::Path.
inline constexpr std::size_t kSegmentParameters = 9;

struct SymbolicPose {
  rumex::gen::Expr x, y, heading;
};

// The pose after arc length `sigma` on a circle of curvature `kappa` from `from`:
// x + sigma sinc(kappa sigma / 2) cos(heading + kappa sigma / 2), likewise y.
SymbolicPose advance(const SymbolicPose& from, rumex::gen::Expr kappa, rumex::gen::Expr sigma);

// p(s) for s in [0, 1]; `segment` holds the kSegmentParameters values above.
SymbolicPose dubins_reference(rumex::gen::Expr s, const std::array<rumex::gen::Expr, kSegmentParameters>& segment);

}  // namespace rumex::models
