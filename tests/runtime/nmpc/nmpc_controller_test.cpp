// NmpcController's own guarantees, one solve at a time: what it does when
// Ipopt struggles. (The closed loop over whole tours is tests/runtime/sim.)
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "../../support/untimed_settings.hpp"
#include "degenerate_band_approach.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

// From a noisy meadow run (slip 0.005, 1 cm fixes): a 0.48 m RSL segment
// between two close weeds, and the robot's estimate at rest on its start
// after the dwell, a few millimetres off. Reaching its end takes the whole
// horizon at the rate limits, so most rows are active together.
const dubins::Pose kFrom{0.89519319031387568, 12.832755923271179, 3.7699111843077517};
const dubins::Pose kTo{0.43984763394109905, 12.723609480075538, 3.2201324699295375};
const std::array<std::array<double, 3>, 4> kRestingStates{{{0.884560, 12.824123, 28.899987},
                                                            {0.908546, 12.828329, 22.663259},
                                                            {0.908137, 12.828274, 22.663477},
                                                            {0.909054, 12.828011, 22.663421}}};

}  // namespace

TEST_CASE("a robot at rest on a short segment's start gets a solved first step and drives off") {
  const dubins::Path segment = dubins::shortest_path(kFrom, kTo, 0.55);
  for (const auto& state : kRestingStates) {
    INFO("state " << state[0] << ", " << state[1] << ", " << state[2]);
    nmpc::NmpcController controller(unicycle_nlp, test::untimed());
    controller.set_segment(segment, state[2]);
    const nmpc::StepResult first = controller.step(state);
    CHECK(first.status == nlp::SolveStatus::kSolved);
    CHECK_FALSE(first.fallback);
    CHECK(first.input[0] > 0.0);  // it moves: a replay from rest would stand still
    CHECK(first.s > 0.9);
    CHECK(controller.failed_solves() == 0);
  }
}

TEST_CASE("a solve that runs out of iterations is solved again from a cold start in the same step") {
  // From Ipopt's default starting barrier (0.1) the filter line search cycles
  // for all 200 iterations from these states; the second attempt must rescue
  // the step rather than fall back to a stale prediction.
  nmpc::NmpcSettings settings = test::untimed();
  settings.ipopt.numeric_options["mu_init"] = 0.1;
  const dubins::Path segment = dubins::shortest_path(kFrom, kTo, 0.55);
  for (const auto& state : kRestingStates) {
    INFO("state " << state[0] << ", " << state[1] << ", " << state[2]);
    nmpc::NmpcController controller(unicycle_nlp, settings);
    controller.set_segment(segment, state[2]);
    const nmpc::StepResult first = controller.step(state);
    CHECK(controller.second_attempts() == 1);
    CHECK(first.status == nlp::SolveStatus::kSolved);
    CHECK_FALSE(first.fallback);
    CHECK(first.iterations > settings.ipopt.max_iter);  // both attempts counted
  }
}

TEST_CASE("a terminal band that noise left reachable only just is solved with a softer band in the same step") {
  // The band as `rumex run` sets it for slip 0.01: half the slip a sample.
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  nmpc::Tuning tuning;
  tuning.terminal_tolerance = {0.005, 0.005};
  controller.set_tuning(tuning);
  controller.set_segment(test::degenerate_band_retry_loop(), test::kEstimatesOnTheLoop[0][2]);
  controller.set_last_input(test::kInputBeforeTheLoop);
  nmpc::StepResult last;
  for (const auto& estimate : test::kEstimatesOnTheLoop) last = controller.step(estimate);
  // The hard-banded problem at the last state is the degenerate one (its
  // first solve ran out of iterations), and the step still returns a solved
  // prediction, not a fallback.
  CHECK(controller.second_attempts() == 1);
  CHECK(controller.extra_solves() == 1);  // the cold start with the softer band did it
  CHECK(last.iterations > nmpc::NmpcSettings::default_ipopt_options().max_iter);
  CHECK(last.status == nlp::SolveStatus::kSolved);
  CHECK_FALSE(last.fallback);
  CHECK(controller.failed_solves() == 0);
  // Within every limit: at most the top speed, no tighter than r_min.
  CHECK(last.input[0] <= 0.5);
  CHECK(last.input[0] >= 0.5 * std::fabs(last.input[1]) - 1e-8);
}

TEST_CASE("a solve without iterations to spare fails plainly: no second attempt, the last prediction replayed") {
  nmpc::NmpcSettings settings = test::untimed();
  const dubins::Path segment = dubins::shortest_path(kFrom, kTo, 0.55);
  nmpc::NmpcController controller(unicycle_nlp, settings);
  controller.set_segment(segment, kRestingStates[0][2]);
  controller.set_max_iterations(0);  // the solver-failure fault of sim::Fault
  const nmpc::StepResult first = controller.step(kRestingStates[0]);
  CHECK(first.fallback);
  CHECK(controller.second_attempts() == 0);
  CHECK(first.input == std::vector<double>{0.0, 0.0});  // no prediction yet: brake from rest
}

TEST_CASE("step() before any segment is refused: there is nothing to drive toward") {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  const std::array<double, 3> state{0.0, 0.0, 0.0};
  REQUIRE_THROWS_AS(controller.step(state), std::logic_error);
  controller.set_segment(dubins::shortest_path({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 0.55), 0.0);
  CHECK(controller.step(state).status == nlp::SolveStatus::kSolved);
}

TEST_CASE("a step tells a prediction on track from one that converged but cannot reach its reference") {
  const dubins::Path segment = dubins::shortest_path({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.55);
  SECTION("on the segment's start: x(N) ends on p(s), no slack") {
    nmpc::NmpcController controller(unicycle_nlp, test::untimed());
    controller.set_segment(segment, 0.0);
    const nmpc::StepResult r = controller.step(std::array{0.0, 0.0, 0.0});
    REQUIRE(r.status == nlp::SolveStatus::kSolved);
    CHECK(r.reaches_reference());
    CHECK(r.terminal_distance_m <= 1e-3 + 1e-6);  // the band's position tolerance
  }
  SECTION("3 m beside it, facing away: a horizon of 2 s at 0.5 m/s cannot get there") {
    nmpc::NmpcController controller(unicycle_nlp, test::untimed());
    controller.set_segment(segment, 0.0);
    const nmpc::StepResult r = controller.step(std::array{1.5, 3.0, std::numbers::pi / 2});
    REQUIRE(r.status == nlp::SolveStatus::kSolved);
    CHECK_FALSE(r.reaches_reference());
    CHECK(r.terminal_slack > 100.0);        // in tolerances of 1 mm: metres off
    CHECK(r.terminal_distance_m > 1.0);
  }
}
