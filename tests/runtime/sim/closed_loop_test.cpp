// The whole local layer in closed loop: generated unicycle NMPC, tour follower
// and simulated plant, over a fixed tour with a tight turn and a CCC segment.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>

#include "../../support/applied_inputs.hpp"
#include "../../support/fixed_tour.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_accel_nlp.h"
#include "unicycle_nlp.h"

using namespace rumex;
constexpr double kPi = std::numbers::pi;

namespace {

using rumex::test::fixed_tour;
using rumex::test::untimed;
constexpr double kRadius = rumex::test::kTourRadius;

bool is_ccc(dubins::Word w) { return w == dubins::Word::kLRL || w == dubins::Word::kRLR; }

using rumex::test::check_applied_inputs;

// How far the prediction's last pose is from p(s) on the segment: x, y, heading.
std::array<double, 3> terminal_miss(const nmpc::StepResult& out, const dubins::Path& segment) {
  const std::vector<double>& end = out.predicted_states.back();
  const dubins::Pose target = segment.pose_at(out.s * segment.length_m());
  return {std::fabs(end[0] - target.x_m), std::fabs(end[1] - target.y_m),
          std::fabs(std::remainder(end[2] - target.heading_rad, 2 * kPi))};
}

}  // namespace

TEST_CASE("the fixed tour has what the closed-loop test needs", "[sim][tour]") {
  const auto tour = fixed_tour();
  REQUIRE(tour.size() == 10);
  bool has_ccc = false, has_tight_turn = false;
  for (const auto& seg : tour) {
    has_ccc = has_ccc || is_ccc(seg.word);
    for (const auto& piece : seg.pieces)
      has_tight_turn = has_tight_turn || (piece.curvature_per_m != 0.0 && piece.length_m >= kPi * kRadius * 0.9);
  }
  CHECK(has_ccc);
  CHECK(has_tight_turn);
}

TEST_CASE("closed loop over ten weeds: every weed within 5 cm, every constraint, every solve", "[sim][closed-loop]") {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  const auto result = sim::simulate(controller, fixed_tour(), {0.0, 0.0, 0.0});
  REQUIRE(result.finished);
  REQUIRE(result.visits.size() == 10);
  for (const auto& v : result.visits) {
    INFO("weed " << v.segment);
    CHECK(v.final_error_m <= 0.05);
  }
  CHECK(result.solver_failures == 0);
  for (const auto& row : result.log) CHECK_FALSE(row.fallback);
  // Without noise nothing needs recovering.
  CHECK(result.trouble.retries == 0);
  CHECK(result.trouble.rejoins == 0);
  CHECK(result.trouble.weeds_missed == 0);
  check_applied_inputs(result);
}

TEST_CASE("without noise the terminal slacks stay unused: every prediction ends in the 1 mm band of p(s)",
          "[sim][closed-loop][terminal]") {
  // The band is softened by an exact penalty (models/ocp); where it can be
  // reached the solution must be the hard-constrained one. Each segment of
  // the tour from rest at its start, until the reference reaches its end.
  const double tolerance = unicycle_nlp.p_default[UNICYCLE_NLP_P_TERMINAL_TOLERANCE];
  int solves = 0;
  for (const dubins::Path& segment : fixed_tour()) {
    nmpc::NmpcController controller(unicycle_nlp, untimed());
    std::vector<double> state{segment.start.x_m, segment.start.y_m, segment.start.heading_rad};
    controller.set_segment(segment, state[2]);
    for (int step = 0; step < 400; ++step) {
      const nmpc::StepResult out = controller.step(state);
      REQUIRE_FALSE(out.fallback);
      ++solves;
      const auto miss = terminal_miss(out, segment);
      INFO("segment from (" << segment.start.x_m << ", " << segment.start.y_m << "), step " << step << ", s " << out.s);
      // 1 um of numerical slack: with the default cost (issue 17's progress
      // reward) the optimum lies on the band's edge, where Ipopt's barrier
      // leaves the slack at about 1e-5 tolerances (measured: 2.5e-8 m).
      for (double m : miss) CHECK(m <= tolerance + 1e-6);
      if (out.s >= 0.999) break;
      state = sim::integrate(unicycle_nlp, state, out.input, UNICYCLE_NLP_DT_S, 10);
    }
  }
  CHECK(solves > 300);
}

TEST_CASE("the terminal slack weight is what keeps the band: priced low, predictions leave it", "[sim][terminal]") {
  const auto path = dubins::shortest_path({0.0, 0.0, 0.0}, {3.0, 0.5, 0.0}, kRadius);
  const double tolerance = unicycle_nlp.p_default[UNICYCLE_NLP_P_TERMINAL_TOLERANCE];
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  nmpc::Tuning cheap;
  cheap.terminal_slack_weight = 1e-4;
  controller.set_tuning(cheap);
  std::vector<double> state{0.0, 0.0, 0.0};
  controller.set_segment(path, state[2]);
  double largest_miss = 0.0;
  for (int step = 0; step < 30; ++step) {
    const nmpc::StepResult out = controller.step(state);
    REQUIRE_FALSE(out.fallback);
    const auto miss = terminal_miss(out, path);
    largest_miss = std::max(largest_miss, std::hypot(miss[0], miss[1]));
    state = sim::integrate(unicycle_nlp, state, out.input, UNICYCLE_NLP_DT_S, 10);
  }
  CHECK(largest_miss > 10 * tolerance);
  nmpc::Tuning none;
  none.terminal_slack_weight = 0.0;
  CHECK_THROWS_WITH(controller.set_tuning(none), Catch::Contains("slack weight must be positive"));
}

TEST_CASE("an obstacle beside the path, in the way of the robot's shortcut, keeps its clearance",
          "[sim][closed-loop][obstacle]") {
  // Left of segment 5, 1 cm outside the clearance disc of the planned path,
  // where the unconstrained robot cuts the corner (measured: 6.7 cm inside).
  const nmpc::Circle obstacle{4.4923, 2.5916, 0.05};
  const double robot_radius = 0.25, clearance = obstacle.radius_m + robot_radius;
  const auto tour = fixed_tour();
  double path_distance = 1e9;
  for (const auto& pose : dubins::sample(tour[5], 0.005))
    path_distance = std::min(path_distance, std::hypot(pose.x_m - obstacle.x_m, pose.y_m - obstacle.y_m));
  REQUIRE(path_distance > clearance);  // the planned path itself is clear

  auto closest_approach = [&](const sim::SimulationResult& r) {
    double closest = 1e9;
    for (const auto& row : r.log) closest = std::min(closest, std::hypot(row.state[0] - obstacle.x_m, row.state[1] - obstacle.y_m));
    return closest;
  };
  nmpc::NmpcSettings settings = untimed();
  settings.robot_radius_m = robot_radius;
  {
    nmpc::NmpcController blind(unicycle_nlp, settings);
    REQUIRE(closest_approach(sim::simulate(blind, tour, {0.0, 0.0, 0.0})) < clearance);  // it would hit
  }
  nmpc::NmpcController controller(unicycle_nlp, settings);
  controller.set_obstacles(std::vector{obstacle});
  const auto result = sim::simulate(controller, tour, {0.0, 0.0, 0.0});
  REQUIRE(result.finished);
  REQUIRE(result.visits.size() == 10);
  for (const auto& v : result.visits) CHECK(v.final_error_m <= 0.05);
  CHECK(closest_approach(result) >= clearance - 1e-6);
  CHECK(result.solver_failures == 0);
  check_applied_inputs(result);
}

TEST_CASE("on a straight segment the robot converges to the end and stops", "[sim][closed-loop]") {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  const std::vector tour{dubins::shortest_path({0, 0, 0}, {3.0, 0.0, 0.0}, kRadius)};
  sim::SimulationSettings settings;
  settings.follower.dwell_s = 3.0;
  const auto result = sim::simulate(controller, tour, {0.0, 0.0, 0.0}, settings);
  REQUIRE(result.finished);
  REQUIRE(result.visits.size() == 1);
  CHECK(result.visits[0].final_error_m <= 0.01);
  const auto& last = result.log.back();
  CHECK(std::fabs(last.state[0] - 3.0) <= 0.01);
  CHECK(std::fabs(last.state[1]) <= 1e-6);
  // During the dwell the robot stands (below the stop speed) and keeps closing
  // in on the weed, x rising monotonically, without passing it by more than
  // the terminal tolerance the model allows x(N) (1 mm by default).
  const double terminal_tolerance_m = unicycle_nlp.p_default[controller.layout().terminal_tolerance.offset];
  REQUIRE(terminal_tolerance_m == 1e-3);
  double previous_x = 0.0;
  for (const auto& row : result.log) {
    if (row.phase != nmpc::Phase::kDwelling) continue;
    CHECK(row.input[0] < settings.follower.stop_speed_mps);
    CHECK(row.state[0] >= previous_x);
    CHECK(row.state[0] <= 3.0 + terminal_tolerance_m + 1e-6);  // on the band's edge, to Ipopt's accuracy
    previous_x = row.state[0];
  }
}

TEST_CASE("the acceleration model drives the same tour with the same controller and simulator",
          "[sim][closed-loop][model]") {
  // models/unicycle_accel: v and omega are states, accelerations the inputs.
  nmpc::NmpcController controller(unicycle_accel_nlp, untimed());
  REQUIRE(controller.layout().nx == 5);
  const auto result = sim::simulate(controller, fixed_tour(), {0.0, 0.0, 0.0, 0.0, 0.0});
  REQUIRE(result.finished);
  REQUIRE(result.visits.size() == 10);
  for (const auto& v : result.visits) CHECK(v.final_error_m <= 0.05);
  CHECK(result.solver_failures == 0);
  const double tol = 1e-6;
  for (const auto& row : result.log) {
    INFO("t = " << row.t_s << " s");
    CHECK(std::fabs(row.input[0]) <= 0.5 + tol);  // the paper's rate limits, as bounds
    CHECK(std::fabs(row.input[1]) <= 1.9 + tol);
    const double v = row.state[3], w = row.state[4];
    CHECK(v <= 0.5 + tol);
    CHECK(v >= 0.5 * std::fabs(w) - tol);  // turning radius, on the velocity states
  }
}

TEST_CASE("with seeded noise the robot still stops on every weed, and the same seed repeats the run",
          "[sim][closed-loop][noise]") {
  auto tour = fixed_tour();
  tour.resize(3);  // straight, quarter turn, tight half turn
  sim::SimulationSettings settings;
  settings.plant.process_noise_std = 0.001;      // 1 mm / 1 mrad per sample
  settings.plant.measurement_noise_std = 0.002;  // 2 mm / 2 mrad
  settings.plant.seed = 42;
  auto run = [&] {
    nmpc::NmpcController controller(unicycle_nlp, untimed());
    return sim::simulate(controller, tour, {0.0, 0.0, 0.0}, settings);
  };
  const auto first = run();
  REQUIRE(first.finished);
  REQUIRE(first.visits.size() == 3);
  for (const auto& v : first.visits) CHECK(v.final_error_m <= 0.05);
  // The exact terminal pose is often out of reach here: millimetres of
  // measurement noise in the last centimetres, which a forward-only robot
  // turning no tighter than r_min cannot take out. With the hard terminal
  // band 138 of ~300 solves failed; the softened band (an exact penalty on
  // slacks) keeps every solve feasible.
  CHECK(first.solver_failures == 0);
  const auto second = run();
  REQUIRE(second.log.size() == first.log.size());
  CHECK(second.log.back().state == first.log.back().state);
}

// The tour's first five legs (its straight, quarter turn, tight half turn and
// CCC loop): the whole tour twice cost the sanitizer build two minutes.
TEST_CASE("the tour's first five legs with MUMPS and with our LDL^T: same weeds, same final errors, no failures",
          "[sim][closed-loop][linear-solver]") {
  auto legs = fixed_tour();
  legs.resize(5);
  auto run_with = [&](const std::string& linear_solver) {
    nmpc::NmpcSettings settings = untimed();
    settings.ipopt.linear_solver = linear_solver;
    nmpc::NmpcController controller(unicycle_nlp, settings);
    return sim::simulate(controller, legs, {0.0, 0.0, 0.0});
  };
  const auto mumps = run_with("mumps");
  const auto ours = run_with(nlp::kSuiteSparseLinearSolver);
  REQUIRE(mumps.visits.size() == legs.size());
  REQUIRE(ours.visits.size() == legs.size());
  CHECK(ours.solver_failures == 0);
  CHECK(mumps.solver_failures == 0);
  for (std::size_t k = 0; k < legs.size(); ++k) {
    INFO("weed " << k << ": MUMPS " << mumps.visits[k].final_error_m << " m, ours " << ours.visits[k].final_error_m);
    CHECK(std::fabs(ours.visits[k].final_error_m - mumps.visits[k].final_error_m) <= 1e-4);
  }
}
