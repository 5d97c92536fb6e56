// The tour follower's retry of a weed it stopped beside: at which heading it
// comes back, where a forward-only robot needs room to leave the weed again.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "../../support/unicycle_motion.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

constexpr double kRho_m = 0.55;
constexpr double kPi = std::numbers::pi;
// The weed, reached heading south-east; the next one 3.6 m south of it.
const dubins::Pose kWeed{0.0, 0.0, -kPi / 4}, kSouth{0.0, -3.6, -kPi / 2};
// Where the robot stands when the retry is decided: 10 cm south-west of the
// weed, turned 10 degrees left of the plan (slip while stopping).
const std::vector kPushed{-0.06, -0.085, -kPi / 4 + 0.17};

// A fence whose east side runs north-south `east_m` east of the weed.
freespace::FieldShapes fence_east_at(double east_m) {
  freespace::FieldShapes shapes;
  shapes.boundary = freespace::Polygon{{{-8.0, -8.0}, {east_m, -8.0}, {east_m, 8.0}, {-8.0, 8.0}}};
  return shapes;
}

// Drives the plan from 2.8 m north-west of the weed onto it, noise-free, and
// pushes the robot to kPushed as it begins to dwell: 10.4 cm off, beyond
// twice the tolerance, is a retry at once. Returns the retry's path.
dubins::Path retry_path(const std::shared_ptr<const freespace::FreeSpace>& keep_within,
                        const dubins::Pose& next = kSouth) {
  const dubins::Pose start{-2.0, 2.0, -kPi / 4};
  const std::vector tour{dubins::shortest_path(start, kWeed, kRho_m), dubins::shortest_path(kWeed, next, kRho_m)};
  nmpc::FollowerSettings settings;
  settings.turning_radius_m = kRho_m;
  settings.keep_within = keep_within;
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  nmpc::TourFollower follower(controller, tour, settings);
  std::vector<double> state{start.x_m, start.y_m, start.heading_rad};
  bool pushed = false;
  constexpr double kDt = 0.1;
  for (double t = 0.0; t < 40.0; t += kDt) {
    const auto out = follower.update(state, t, true, 0.0);
    if (out.event == nmpc::Event::kRetry) {
      REQUIRE(pushed);
      return follower.current_path();
    }
    REQUIRE(out.segment == 0);
    if (out.phase == nmpc::Phase::kDwelling && !pushed) {
      state = kPushed;
      pushed = true;
      continue;
    }
    test::move_unicycle(state, out.step.input, kDt);
  }
  FAIL("no retry within 40 s");
  return {};
}

bool way_on_is_free(const freespace::FreeSpace& keep, const dubins::Pose& at) {
  return keep.is_free(dubins::shortest_path(at, kSouth, kRho_m));
}

// The shortest path from kPushed to the weed at any of 3600 headings that
// keeps within `keep`.
dubins::Path shortest_free_at_any_heading(const freespace::FreeSpace& keep) {
  std::optional<dubins::Path> best;
  for (int k = 0; k < 3600; ++k) {
    const dubins::Path p = dubins::shortest_path({kPushed[0], kPushed[1], kPushed[2]},
                                                 {kWeed.x_m, kWeed.y_m, 2 * kPi * k / 3600}, kRho_m);
    if (keep.is_free(p) && (!best || p.length_m() < best->length_m())) best = p;
  }
  REQUIRE(best);
  return *best;
}

}  // namespace

TEST_CASE("a retry beside the fence comes back at a heading from which the robot can turn away",
          "[nmpc][follower][retry]") {
  // keep_within's line 0.34 m east of the weed: the plan's right turn south
  // from the weed swings 0.16 m east, a turn south from facing east 0.55 m.
  const auto keep = std::make_shared<const freespace::FreeSpace>(fence_east_at(0.84), 0.5);
  // The precondition: the shortest retry keeps within the fence, but comes
  // back facing it (east), where no path on keeps within.
  const dubins::Path shortcut = shortest_free_at_any_heading(*keep);
  REQUIRE_FALSE(way_on_is_free(*keep, shortcut.end()));
  REQUIRE(way_on_is_free(*keep, kWeed));

  const dubins::Path retry = retry_path(keep);
  CHECK(retry.start.x_m == Approx(kPushed[0]).margin(1e-9));
  CHECK(retry.start.y_m == Approx(kPushed[1]).margin(1e-9));
  CHECK(std::hypot(retry.end().x_m - kWeed.x_m, retry.end().y_m - kWeed.y_m) < 1e-9);
  CHECK(keep->is_free(retry));
  CHECK(way_on_is_free(*keep, retry.end()));
}

TEST_CASE("a retry in the open comes back at the heading that makes it and the leg on shortest together",
          "[nmpc][follower][retry]") {
  // The same stop with the fence 3 m off: only the weed's position matters.
  const auto keep = std::make_shared<const freespace::FreeSpace>(fence_east_at(3.0), 0.5);
  const dubins::Path at_plan = dubins::shortest_path({kPushed[0], kPushed[1], kPushed[2]}, kWeed, kRho_m);
  // The next weed 2.5 m east: a turn then a straight line reach the weed
  // facing east, from where the leg on is straight.
  const dubins::Path east = retry_path(keep, {2.5, 0.0, 0.0});
  CHECK(std::hypot(east.end().x_m - kWeed.x_m, east.end().y_m - kWeed.y_m) < 1e-9);
  CHECK(std::fabs(std::remainder(east.end().heading_rad, 2 * kPi)) < 0.1);
  CHECK(east.length_m() < at_plan.length_m());
  // The next weed 0.6 m straight on along the plan's heading: facing east
  // it lies inside the robot's right turning circle and the leg on needs a
  // loop; the retry comes back at the plan's heading, the longer way to the
  // weed (small field under slip: a loop of 7 s saved).
  const dubins::Pose ahead{0.6 * std::cos(kWeed.heading_rad), 0.6 * std::sin(kWeed.heading_rad), kWeed.heading_rad};
  REQUIRE(dubins::shortest_path(east.end(), ahead, kRho_m).length_m() > 3.0);  // the precondition: that loop
  const dubins::Path on = retry_path(keep, ahead);
  CHECK(std::hypot(on.end().x_m - kWeed.x_m, on.end().y_m - kWeed.y_m) < 1e-9);
  CHECK(std::remainder(on.end().heading_rad - kWeed.heading_rad, 2 * kPi) == Approx(0.0).margin(1e-9));
  CHECK(on.length_m() > east.length_m());
}
