// The tour follower's last metre to a weed under localisation noise: how fast
// it comes in, and that a dwelling robot stands.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "../../support/unicycle_motion.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

constexpr double kDt = 0.1;
const dubins::Pose kWeed{1.0, 0.0, 0.0};

// One sample of the approach as the follower saw it and what it applied.
struct Sample {
  double t_s;
  double distance_m;  // robot to weed when the follower was asked
  double speed_mps;   // the forward speed it applied
  nmpc::Phase phase;
};

struct ApproachRun {
  std::vector<Sample> samples;
  nmpc::WeedVisit visit;
  bool retried = false;
};

// Drives one straight metre to the weed at (1, 0) with the estimate's
// standard deviation `std_m` at every sample; `push(t, phase, state)` may
// move the robot (a slip) before the follower sees it.
ApproachRun approach(double std_m, const nmpc::FollowerSettings& settings,
                     const std::function<void(double, nmpc::Phase, std::vector<double>&)>& push = {}) {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  nmpc::TourFollower follower(controller, {dubins::shortest_path({0.0, 0.0, 0.0}, kWeed, 0.55)}, settings);
  std::vector<double> state{0.0, 0.0, 0.0};
  nmpc::Phase phase = nmpc::Phase::kDriving;
  ApproachRun run;
  for (double t = 0.0; t < 40.0 && !follower.done(); t += kDt) {
    if (push) push(t, phase, state);
    const auto out = follower.update(state, t, true, std_m);
    phase = out.phase;
    run.samples.push_back({t, std::hypot(state[0] - kWeed.x_m, state[1] - kWeed.y_m), out.step.input[0], phase});
    if (out.event == nmpc::Event::kRetry) {
      run.retried = true;
      return run;
    }
    test::move_unicycle(state, out.step.input, kDt);
  }
  if (!follower.visits().empty()) run.visit = follower.visits().front();
  return run;
}

double treated_at(const ApproachRun& run) {
  REQUIRE_FALSE(run.retried);
  REQUIRE_FALSE(run.visit.missed);
  return run.visit.treated_at_s;
}

}  // namespace

TEST_CASE("known to 1 cm, the robot comes in no faster than stops it 5 cm short of the weed, then creeps",
          "[nmpc][follower][approach]") {
  const nmpc::FollowerSettings settings;  // margin 5 sigmas, creep 5 cm/s
  constexpr double kStd_m = 0.01, kStep_mps = 0.05;  // the unicycle's rate limit on v per sample
  const double deceleration = kStep_mps / kDt;
  const ApproachRun run = approach(kStd_m, settings);
  REQUIRE(run.samples.size() > 2);
  int bound_by_the_limit = 0;
  for (std::size_t k = 1; k < run.samples.size(); ++k) {
    const Sample& s = run.samples[k];
    if (s.phase != nmpc::Phase::kDriving) continue;
    const double room_m = std::max(0.0, s.distance_m - settings.approach_margin_sigmas * kStd_m);
    const double limit = std::sqrt(settings.approach_creep_mps * settings.approach_creep_mps + 2 * deceleration * room_m);
    CAPTURE(s.t_s, s.distance_m, s.speed_mps, limit);
    CHECK(s.speed_mps <= std::max(limit, run.samples[k - 1].speed_mps - 0.9 * kStep_mps) + 1e-6);
    if (s.speed_mps > limit - 1e-3 && s.distance_m < 0.2) ++bound_by_the_limit;
  }
  CHECK(bound_by_the_limit >= 3);
  treated_at(run);
  CHECK(run.visit.final_error_m < 0.005);
}

TEST_CASE("known exactly, the approach is the one without a speed limit", "[nmpc][follower][approach]") {
  nmpc::FollowerSettings unlimited;
  unlimited.approach_margin_sigmas = 0.0;
  // Not bit for bit: the limit is the braking the solver plans, so it binds
  // at rounding level; within one sample.
  CHECK(treated_at(approach(0.0, nmpc::FollowerSettings{})) ==
        Approx(treated_at(approach(0.0, unlimited))).margin(kDt + 1e-9));
}

TEST_CASE("dwelling, the robot stands, even where its last prediction drove on", "[nmpc][follower][dwell]") {
  // Slip pushes the stopping robot 2 cm back and 2 cm sideways: the solve
  // from there plans a manoeuvre back onto the weed, and the stop ends at
  // rest before it begins. Replayed while dwelling (as the follower did),
  // the manoeuvre drove the "dwelling" robot at 5 cm/s.
  int stopping = 0;
  bool pushed = false;
  const auto slip = [&](double, nmpc::Phase phase, std::vector<double>& state) {
    if (phase == nmpc::Phase::kStopping && ++stopping == 4) {
      state[0] -= 0.02;
      state[1] += 0.02;
      pushed = true;
    }
  };
  const ApproachRun run = approach(0.01, nmpc::FollowerSettings{}, slip);
  REQUIRE(pushed);
  int dwelling = 0;
  for (const Sample& s : run.samples) {
    if (s.phase != nmpc::Phase::kDwelling) continue;
    ++dwelling;
    CAPTURE(s.t_s, s.speed_mps);
    CHECK(std::fabs(s.speed_mps) < nmpc::FollowerSettings{}.stop_speed_mps);
  }
  CHECK(dwelling >= 10);
}

TEST_CASE("given a slack, an approach the plan ends on a turn ends on a straight line, where that costs no more than the slack",
          "[nmpc][follower][approach]") {
  // The plan turns onto the weed at (2, 1) facing north, and drives on north
  // to the next, 0.8 m on. A turn then a straight line reach the weed
  // sooner, facing north-east, but the leg on from there needs a loop.
  constexpr double kRho = 0.55;
  const dubins::Pose start{0.0, 0.0, 0.0}, weed{2.0, 1.0, std::numbers::pi / 2}, next{2.0, 1.8, std::numbers::pi / 2};
  const std::vector tour{dubins::shortest_path(start, weed, kRho), dubins::shortest_path(weed, next, kRho)};
  REQUIRE(tour[0].pieces[2].length_m > 0.1);  // the plan ends on a turn

  const auto first_path = [&](double slack_m) {
    nmpc::NmpcController controller(unicycle_nlp, test::untimed());
    nmpc::FollowerSettings settings;
    settings.turning_radius_m = kRho;
    settings.straight_finish_slack_m = slack_m;
    nmpc::TourFollower follower(controller, tour, settings);
    (void)follower.update(std::vector{start.x_m, start.y_m, start.heading_rad}, 0.0);
    return follower.current_path();
  };
  const auto ends_straight = [](const dubins::Path& p) {
    return p.pieces[2].length_m < 1e-9 && p.pieces[1].curvature_per_m == 0.0;
  };
  const dubins::Path straight = first_path(10.0);
  REQUIRE(ends_straight(straight));
  CHECK(straight.end().x_m == Approx(weed.x_m).margin(1e-9));
  CHECK(straight.end().y_m == Approx(weed.y_m).margin(1e-9));
  const double planned_m = tour[0].length_m() + tour[1].length_m();
  const double extra_m = straight.length_m() + dubins::shortest_path(straight.end(), next, kRho).length_m() - planned_m;
  REQUIRE(extra_m > 0.02);  // the precondition: the straight finish costs something here

  CHECK(ends_straight(first_path(extra_m + 0.01)));
  const dubins::Path within_less = first_path(extra_m - 0.01);
  CHECK(within_less.length_m() == Approx(tour[0].length_m()).margin(1e-12));
  CHECK_FALSE(ends_straight(within_less));
  CHECK(first_path(0.0).length_m() == Approx(tour[0].length_m()).margin(1e-12));  // the default: the plan

  SECTION("the last weed of a tour that may go on is reached at the plan's heading; of one that ends, straight") {
    // The same approach with no leg on known: alone, the straight finish is
    // the shorter, but where more legs may follow (a live mission hands its
    // follower a leg at a time) it could cost the next one a loop.
    REQUIRE(straight.length_m() < tour[0].length_m());
    const auto last_path = [&](bool may_go_on) {
      nmpc::NmpcController controller(unicycle_nlp, test::untimed());
      nmpc::FollowerSettings settings;
      settings.turning_radius_m = kRho;
      settings.straight_finish_slack_m = 10.0;
      settings.tour_may_go_on = may_go_on;
      nmpc::TourFollower follower(controller, {tour[0]}, settings);
      (void)follower.update(std::vector{start.x_m, start.y_m, start.heading_rad}, 0.0);
      return follower.current_path();
    };
    CHECK(ends_straight(last_path(false)));
    const dubins::Path may_go_on = last_path(true);
    CHECK_FALSE(ends_straight(may_go_on));
    CHECK(may_go_on.length_m() == Approx(tour[0].length_m()).margin(1e-12));
  }
  SECTION("near the fence or an obstacle, the plan's heading at the weed is kept: it is also the way out") {
    // The next weed straight on from the straight finish, so that only the
    // tree decides.
    const double h = straight.end().heading_rad;
    const dubins::Pose ahead{weed.x_m + 2.5 * std::cos(h), weed.y_m + 2.5 * std::sin(h), h};
    const std::vector on{tour[0], dubins::shortest_path(weed, ahead, kRho)};
    const auto with_tree_at = [&](double x_m, double y_m) {
      freespace::FieldShapes shapes;
      shapes.circles.push_back(freespace::Circle{{x_m, y_m}, 0.2});
      nmpc::NmpcController controller(unicycle_nlp, test::untimed());
      nmpc::FollowerSettings settings;
      settings.turning_radius_m = kRho;
      settings.straight_finish_slack_m = 10.0;
      settings.keep_within = std::make_shared<const freespace::FreeSpace>(shapes, 0.5);
      nmpc::TourFollower follower(controller, on, settings);
      (void)follower.update(std::vector{start.x_m, start.y_m, start.heading_rad}, 0.0);
      return follower.current_path();
    };
    CHECK(ends_straight(with_tree_at(2.0, -2.5)));  // far: as without it
    // South-east of the weed, 0.2 m beyond keep_within's margin, clear of
    // both straight legs.
    const dubins::Path near = with_tree_at(2.6, 0.3);
    CHECK_FALSE(ends_straight(near));
    CHECK(near.length_m() == Approx(tour[0].length_m()).margin(1e-12));
  }
}

TEST_CASE("within keep_within's margin of an obstacle the robot drives no faster than the near-obstacle speed",
          "[nmpc][follower][approach]") {
  // A straight 4 m past a post 0.5 m beside its middle: the path keeps
  // 0.1 m of the robot's radius, and runs for 0.66 m within keep_within's
  // 0.6 m of the post's centre.
  const dubins::Path segment = dubins::shortest_path({0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, 0.55);
  freespace::FieldShapes shapes;
  shapes.circles.push_back(freespace::Circle{{2.0, 0.5}, 0.1});
  const auto speeds_near_post = [&](double near_obstacle_speed_mps) {
    nmpc::FollowerSettings settings;
    settings.keep_within = std::make_shared<const freespace::FreeSpace>(shapes, 0.5);
    settings.near_obstacle_speed_mps = near_obstacle_speed_mps;
    nmpc::NmpcController controller(unicycle_nlp, test::untimed());
    nmpc::TourFollower follower(controller, {segment}, settings);
    std::vector<double> state{0.0, 0.0, 0.0};
    std::vector<double> near;  // speeds applied within the margin, in order
    for (double t = 0.0; t < 30.0 && !follower.done(); t += kDt) {
      const auto out = follower.update(state, t, true, 0.0);
      if (settings.keep_within->clearance_m(freespace::Point{state[0], state[1]}) < 0.0) near.push_back(out.step.input[0]);
      test::move_unicycle(state, out.step.input, kDt);
    }
    REQUIRE(follower.done());
    REQUIRE_FALSE(follower.visits().front().missed);
    return near;
  };
  const std::vector<double> unlimited = speeds_near_post(std::numeric_limits<double>::infinity());
  REQUIRE_FALSE(unlimited.empty());
  CHECK(*std::max_element(unlimited.begin(), unlimited.end()) == Approx(0.5));  // the precondition: full speed
  const std::vector<double> limited = speeds_near_post(0.25);
  // Braked to it within the rate limit (0.05 m/s a sample) from full speed.
  REQUIRE(limited.size() > 6);
  for (std::size_t i = 5; i < limited.size(); ++i) CHECK(limited[i] <= 0.25 + 1e-9);
}

TEST_CASE("an approach margin, creep speed, near-obstacle speed or straight-finish slack out of range is refused", "[nmpc][follower][approach][errors]") {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  const std::vector tour{dubins::shortest_path({0.0, 0.0, 0.0}, kWeed, 0.55)};
  const double kNaN = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();
  for (const double margin : {-1.0, kNaN, kInf}) {
    nmpc::FollowerSettings s;
    s.approach_margin_sigmas = margin;
    CHECK_THROWS_AS(nmpc::TourFollower(controller, tour, s), std::invalid_argument);
  }
  for (const double creep : {0.0, -0.05, kNaN, kInf}) {
    nmpc::FollowerSettings s;
    s.approach_creep_mps = creep;
    CHECK_THROWS_AS(nmpc::TourFollower(controller, tour, s), std::invalid_argument);
  }
  for (const double slack : {-0.1, kNaN, kInf}) {
    nmpc::FollowerSettings s;
    s.straight_finish_slack_m = slack;
    CHECK_THROWS_AS(nmpc::TourFollower(controller, tour, s), std::invalid_argument);
  }
  for (const double speed : {0.0, -0.25, kNaN}) {
    nmpc::FollowerSettings s;
    s.near_obstacle_speed_mps = speed;
    CHECK_THROWS_AS(nmpc::TourFollower(controller, tour, s), std::invalid_argument);
  }
  nmpc::FollowerSettings off;
  off.approach_margin_sigmas = 0.0;  // no limit: allowed
  CHECK_NOTHROW(nmpc::TourFollower(controller, tour, off));
}
