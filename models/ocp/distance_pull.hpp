// A stage-cost term that ends the crawl onto a weed (issue 17): the distance
// from the predicted position to p(s), smoothed within a radius.
#pragma once

#include "ocp/multiple_shooting.hpp"

namespace rumex::models {

// w_d (sqrt(ex^2 + ey^2 + d^2) - d), with w_d = p("distance_weight") and
// d = p("distance_smoothing") in metres (default 5 cm): quadratic within d of the target
// (curvature w_d / d, so the Hessian stays regular at rest there), linear
// beyond it.
//
// Why linear: the paper's quartic pull, and any quadratic one, fades as the
// robot nears p(1), so every approach ends in an exponential crawl and the
// prediction arrives only at the end of the horizon, at every sample anew. A
// pull of constant strength makes the sum over the horizon, in effect, the
// time to arrive: the robot drives at its speed limit, brakes as late as the
// rate limits allow and then stands on the target for the rest of the
// horizon. w_d = 0 leaves the paper's cost exactly (nmpc::Tuning::paper_cost).
//
// The default weight, measured on the bundled meadow (benchmarks/RESULTS.md,
// "Weeds per hour"): 1.03 x the floor against the paper's 1.61 x. Lighter
// (1, 2) crawls more; heavier (5, 10) holds s back on long segments, where
// the pull toward p(s) outweighs the offset cost, and ended a weed 4.6 cm off.
inline constexpr double kDistanceWeight = 3.0;
// Smaller (2 cm) measured about as fast, larger (10 cm) 1.3 % slower.
inline constexpr double kDistanceSmoothing_m = 0.05;
inline rumex::gen::Expr distance_pull(const rumex::gen::Expr& ex, const rumex::gen::Expr& ey, const ParameterView& p) {
  const rumex::gen::Expr d = p("distance_smoothing")[0];
  return p("distance_weight")[0] * (sqrt(square(ex) + square(ey) + square(d)) - d);
}

}  // namespace rumex::models
