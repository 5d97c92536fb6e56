// The closed loop put through what a field robot meets: noise, dropouts,
// garbage fixes, a slide, a failing or overrunning solver, an unreachable
// weed. Each test names the fault and the outcome it must have.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "../../support/applied_inputs.hpp"
#include "../../support/fixed_tour.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;
using rumex::test::check_applied_inputs;
using rumex::test::fixed_tour;
using rumex::test::untimed;

namespace {

sim::SimulationSettings with_fault(sim::FaultKind kind, double from_s, double duration_s) {
  sim::SimulationSettings s;
  s.faults.push_back({kind, from_s, duration_s});
  return s;
}

sim::SimulationResult run(const sim::SimulationSettings& settings, std::vector<dubins::Path> tour = fixed_tour()) {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  return sim::simulate(controller, tour, {tour[0].start.x_m, tour[0].start.y_m, tour[0].start.heading_rad}, settings);
}

void check_every_weed_treated(const sim::SimulationResult& r, double tolerance_m = 0.05) {
  REQUIRE(r.finished);
  REQUIRE(static_cast<int>(r.visits.size()) == r.weeds_total);
  for (const auto& v : r.visits) {
    INFO("weed " << v.segment << " after " << v.tries << " tries");
    CHECK_FALSE(v.missed);
    CHECK(v.final_error_m <= tolerance_m);
  }
}

// 2 s into the tour the robot drives the first straight at full speed.
constexpr double kFaultAt_s = 2.0;

}  // namespace

TEST_CASE("slip of 5 mm per 5 cm and 1 cm fixes: with the Kalman filter every weed within 5 cm of the truth",
          "[sim][noise][estimation]") {
  sim::SimulationSettings settings;
  settings.plant.process_noise_std = 0.005;
  settings.plant.measurement_noise_std = 0.01;
  settings.plant.seed = 3;
  settings.estimator.kind = estimation::EstimatorKind::kKalman;
  settings.estimator.measurement_std = 0.01;
  settings.estimator.process_std = 0.005;
  const auto r = run(settings);
  check_every_weed_treated(r);
  CHECK(r.trouble.solves_failed == 0);
  check_applied_inputs(r);
}

TEST_CASE("a 1 s dropout is driven through on the model's dead reckoning, without a stop", "[sim][fault]") {
  const auto r = run(with_fault(sim::FaultKind::kDropout, kFaultAt_s, 1.0));
  check_every_weed_treated(r);
  CHECK(r.trouble.measurements_missing == 10);
  CHECK(r.trouble.safe_stop_samples == 0);
  CHECK(r.trouble.solves_failed == 0);
  check_applied_inputs(r);
}

TEST_CASE("a dropout longer than the dead-reckoning limit brakes the robot to a stop, then it resumes",
          "[sim][fault]") {
  const auto r = run(with_fault(sim::FaultKind::kDropout, kFaultAt_s, 3.0));
  check_every_weed_treated(r);
  CHECK(r.trouble.measurements_missing == 30);
  CHECK(r.trouble.safe_stop_samples == 20);  // the 2 s after the first second
  // At full speed and 0.05 m/s per sample the brake needs 1 s: by the end of
  // the blind stretch the robot stands.
  bool stood = false;
  for (const auto& row : r.log)
    if (row.event == nmpc::Event::kSafeStop && row.t_s > kFaultAt_s + 2.5) stood = stood || row.input[0] == 0.0;
  CHECK(stood);
  check_applied_inputs(r);
}

TEST_CASE("NaN fixes for 1 s count as missing and change nothing else", "[sim][fault]") {
  const auto r = run(with_fault(sim::FaultKind::kNonFinite, kFaultAt_s, 1.0));
  check_every_weed_treated(r);
  CHECK(r.trouble.measurements_missing == 10);
  CHECK(r.trouble.solves_failed == 0);
  check_applied_inputs(r);
}

TEST_CASE("fixes half a metre off for 0.3 s are rejected and the estimate stays on the robot", "[sim][fault]") {
  sim::SimulationSettings settings = with_fault(sim::FaultKind::kMeasurementJump, kFaultAt_s, 0.3);
  settings.estimator.kind = estimation::EstimatorKind::kKalman;
  const auto r = run(settings);
  check_every_weed_treated(r);
  CHECK(r.trouble.measurements_rejected == 3);
  CHECK(r.trouble.estimator_resets == 0);
  CHECK(r.trouble.rejoins == 0);
  for (const auto& row : r.log) CHECK(std::hypot(row.estimate[0] - row.state[0], row.estimate[1] - row.state[1]) < 0.05);
  check_applied_inputs(r);
}

TEST_CASE("the robot slides half a metre sideways: the filter gives in, the path is re-planned, every weed treated",
          "[sim][fault]") {
  sim::SimulationSettings settings = with_fault(sim::FaultKind::kPoseJump, kFaultAt_s, 0.0);
  settings.estimator.kind = estimation::EstimatorKind::kKalman;
  const auto r = run(settings);
  check_every_weed_treated(r);
  CHECK(r.trouble.estimator_resets == 1);
  CHECK(r.trouble.rejoins >= 1);
  CHECK(r.trouble.solves_failed == 0);
  check_applied_inputs(r);
}

TEST_CASE("a solver that fails for 1 s: the last good prediction is followed, then braked on, every limit kept",
          "[sim][fault]") {
  const auto r = run(with_fault(sim::FaultKind::kSolverFailure, kFaultAt_s, 1.0));
  check_every_weed_treated(r);
  CHECK(r.trouble.solves_failed == 10);
  CHECK(r.trouble.solves_cut == 0);
  check_applied_inputs(r);
}

TEST_CASE("solves cut by their deadline for 1 s: the previous feasible prediction is applied, the tour completed",
          "[sim][fault][deadline]") {
  const auto r = run(with_fault(sim::FaultKind::kSolverOverrun, kFaultAt_s, 1.0));
  check_every_weed_treated(r);
  CHECK(r.trouble.solves_cut == 10);
  CHECK(r.trouble.solves_failed == 0);
  for (const auto& row : r.log)
    if (row.t_s >= kFaultAt_s && row.t_s < kFaultAt_s + 1.0) CHECK(row.fallback);
  check_applied_inputs(r);
}

TEST_CASE("a computer too slow for its deadline (every solve of the tour cut after 4 iterations): every weed reached",
          "[sim][fault][deadline]") {
  // Unbudgeted, the solves of this tour take 7 iterations at the median and
  // up to 60 where a segment starts from rest. Cut at 4, each resumes from
  // where the last stopped; the previous feasible prediction is applied
  // meanwhile. (Resumed at a barrier parameter of 1e-7 and counted as
  // failures by the follower, the cut solves from rest never became
  // feasible: rejoin after rejoin, weeds missed.)
  sim::SimulationSettings settings = with_fault(sim::FaultKind::kSlowSolver, 0.0, 1e6);
  settings.faults[0].iterations = 4;
  settings.max_time_s = 1000.0;
  const auto r = run(settings);
  check_every_weed_treated(r);
  CHECK(r.trouble.solves_cut > 0);
  CHECK(r.trouble.solves_failed == 0);
  CHECK(r.trouble.rejoins == 0);
  CHECK(r.trouble.weeds_missed == 0);
  for (const auto& row : r.log) CHECK(row.iterations <= 4);
  check_applied_inputs(r);
}

TEST_CASE("an approach that ends beside the weed is retried from where the robot is, and reaches it",
          "[sim][recovery]") {
  // 25 cm left of a straight segment, 30 cm before its end: no path of
  // curvature 1/r_min removes that offset in the distance left.
  const std::vector tour{dubins::shortest_path({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, test::kTourRadius)};
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  const auto r = sim::simulate(controller, tour, {0.7, 0.25, 0.0});
  check_every_weed_treated(r);
  CHECK(r.trouble.retries >= 1);
  CHECK(r.visits[0].tries == 1 + r.trouble.retries);
  check_applied_inputs(r);
}

TEST_CASE("a weed no approach can reach is reported missed after the tries, and the robot goes on",
          "[sim][recovery]") {
  // A tolerance of 10 micrometres: the controller stops within a millimetre,
  // never that close.
  auto tour = fixed_tour();
  tour.resize(2);
  sim::SimulationSettings settings;
  settings.follower.position_tolerance_m = 1e-5;
  settings.follower.aim_tolerance_m = 1e-5;
  settings.follower.max_tries = 2;
  const auto r = run(settings, tour);
  REQUIRE(r.finished);
  REQUIRE(r.visits.size() == 2);
  for (const auto& v : r.visits) {
    CHECK(v.missed);
    CHECK(v.tries == 2);
  }
  CHECK(r.trouble.weeds_missed == 2);
  // Each says when it was given up, the second after the first.
  CHECK(r.visits[0].treated_at_s > 0.0);
  CHECK(r.visits[1].treated_at_s > r.visits[0].treated_at_s);
  CHECK(r.visits[1].treated_at_s <= r.log.back().t_s);
  // It went on to the second weed and stopped on it, as far as the paper asks.
  const dubins::Pose second = tour[1].end();
  CHECK(std::hypot(r.log.back().state[0] - second.x_m, r.log.back().state[1] - second.y_m) < 0.05);
  check_applied_inputs(r);
}

TEST_CASE("a via point given up after a push is not counted as a weed missed", "[sim][recovery]") {
  // The first segment ends on a via point (as a detour's or an exploration's
  // legs do). Half a metre of slip on it with no rejoin allowed gives it
  // up; the follower goes on to the weed it led to, and only weeds count.
  sim::SimulationSettings settings = with_fault(sim::FaultKind::kPoseJump, kFaultAt_s, 0.0);
  settings.follower.max_rejoins = 0;
  const auto tour = fixed_tour();
  settings.ends_on_weed.assign(tour.size(), true);
  settings.ends_on_weed[0] = false;
  const auto r = run(settings, tour);
  REQUIRE(r.finished);
  CHECK(r.visits.size() == tour.size() - 1);
  const auto missed = std::count_if(r.visits.begin(), r.visits.end(), [](const auto& v) { return v.missed; });
  CHECK(r.trouble.weeds_missed == missed);
  CHECK(r.visits.front().segment == 1);
}

TEST_CASE("a robot trapped at an obstacle's edge gives its weeds up in bounded time instead of stalling",
          "[sim][recovery]") {
  // The first weed stands inside a post's clearance, straight ahead: the
  // controller stops the robot on the clearance's edge, facing into it, where
  // a robot that only drives forward cannot move at all. (Planning around
  // obstacles is the mission layer's job; the follower's is not to hang.)
  const auto tour = std::vector{dubins::shortest_path({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, test::kTourRadius),
                                dubins::shortest_path({2.0, 0.0, 0.0}, {2.0, 2.0, 3.14159}, test::kTourRadius)};
  nmpc::NmpcSettings nmpc_settings = untimed();
  nmpc_settings.robot_radius_m = 0.3;
  nmpc::NmpcController controller(unicycle_nlp, nmpc_settings);
  const nmpc::Circle post{2.1, 0.0, 0.1};
  controller.set_obstacles(std::vector{post});
  sim::SimulationSettings settings;
  settings.follower.max_tries = 2;
  const auto r = sim::simulate(controller, tour, {0.0, 0.0, 0.0}, settings);
  REQUIRE(r.finished);
  REQUIRE(r.visits.size() == 2);
  CHECK(r.visits[0].missed);
  CHECK(r.visits[1].missed);
  // Each try has its path at a crawl plus 10 s: two weeds, two tries each.
  CHECK(r.log.back().t_s < 200.0);
  for (const auto& row : r.log) CHECK(std::hypot(row.state[0] - post.x_m, row.state[1] - post.y_m) >= 0.4 - 1e-6);
}
