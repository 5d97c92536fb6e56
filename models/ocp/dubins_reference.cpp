#include "dubins_reference.hpp"

namespace rumex::models {

using rumex::gen::Expr;

SymbolicPose advance(const SymbolicPose& from, Expr kappa, Expr sigma) {
  const Expr half_turn = 0.5 * kappa * sigma;
  const Expr chord = sigma * sinc(half_turn);
  return {from.x + chord * cos(from.heading + half_turn), from.y + chord * sin(from.heading + half_turn),
          from.heading + kappa * sigma};
}

SymbolicPose dubins_reference(Expr s, const std::array<Expr, kSegmentParameters>& segment) {
  const SymbolicPose start{segment[0], segment[1], segment[2]};
  const Expr k1 = segment[3], l1 = segment[4], k2 = segment[5], l2 = segment[6], k3 = segment[7], l3 = segment[8];
  const Expr sigma = s * (l1 + l2 + l3);  // arc length along the whole segment

  // Ends of pieces 1 and 2 depend on parameters only: computed once per call.
  const SymbolicPose end1 = advance(start, k1, l1);
  const SymbolicPose end2 = advance(end1, k2, l2);
  const SymbolicPose on1 = advance(start, k1, sigma);
  const SymbolicPose on2 = advance(end1, k2, sigma - l1);
  const SymbolicPose on3 = advance(end2, k3, sigma - l1 - l2);

  const Expr in1 = sigma <= l1;
  const Expr in2 = sigma <= l1 + l2;
  auto pick = [&](Expr a, Expr b, Expr c) { return select(in1, a, select(in2, b, c)); };
  return {pick(on1.x, on2.x, on3.x), pick(on1.y, on2.y, on3.y), pick(on1.heading, on2.heading, on3.heading)};
}

}  // namespace rumex::models
