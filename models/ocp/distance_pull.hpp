// Two cost terms that end the crawl onto a weed (issue 17): on every stage the
// distance from the predicted position to p(s), smoothed within a radius, and
// on s a reward for the path left behind, so that the first does not hold s back.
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

// The pull toward p(s) resists moving p(s) on: up to w_d per stage and metre,
// N w_d = 60 per metre over the horizon. The paper's offset cost
// q_s (1 - s)^2 pushes s on by 2 q_s (1 - s) / L per metre, which vanishes
// at s = 1 and is weak on a long segment (L metres): without more, the
// robot stood 2.6 cm short of the end of a 25 m straight, at s = 0.999, and
// crawled. A reward of w_p per metre of path left, w_p (1 - s) L, exceeds
// the pull's resistance everywhere, so s reaches 1 as soon as p(1) is in
// reach. w_p = 0 (nmpc::Tuning::paper_cost) leaves the paper's offset cost.
inline constexpr double kProgressWeight = 100.0;

// The parameter blocks these terms read, with the small quadratic weight
// beside the paper's quartic terms (tracking_cost.hpp): every model of
// models/ lists them after its own.
inline std::vector<ParameterBlock> cost_shape_parameters() {
  return {{"quadratic_weight", {1e-3}, "w of the quadratic terms beside the quartic ones"},
          {"distance_weight", {kDistanceWeight}, "w_d of the distance pull, per m"},
          {"distance_smoothing", {kDistanceSmoothing_m}, "d of the distance pull, m"},
          {"progress_weight", {kProgressWeight}, "w_p of the progress reward, per m of segment left"}};
}

inline rumex::gen::Expr progress_reward(const rumex::gen::Expr& s, const ParameterView& p) {
  const Vec& segment = p("segment");  // [x, y, heading, then (curvature, length) of three pieces]
  return p("progress_weight")[0] * (1.0 - s) * (segment[4] + segment[6] + segment[8]);
}
inline rumex::gen::Expr distance_pull(const rumex::gen::Expr& ex, const rumex::gen::Expr& ey, const ParameterView& p) {
  const rumex::gen::Expr d = p("distance_smoothing")[0];
  return p("distance_weight")[0] * (sqrt(square(ex) + square(ey) + square(d)) - d);
}

}  // namespace rumex::models
