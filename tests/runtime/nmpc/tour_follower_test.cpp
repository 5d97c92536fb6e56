// The tour follower's own paths: where the robot ends up somewhere no single
// Dubins path to its weed keeps clear, it drives round what is in the way.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "../../support/untimed_settings.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

constexpr double kRho_m = 0.55;

// A wall 6 m long across the way from the origin to the weed at (3, 0).
freespace::FieldShapes wall_across() {
  freespace::FieldShapes shapes;
  shapes.polygons.push_back(freespace::Polygon{{{1.5, -3.0}, {1.7, -3.0}, {1.7, 3.0}, {1.5, 3.0}}});
  return shapes;
}

}  // namespace

TEST_CASE("pushed to where every Dubins path to the weed runs into a wall, the follower drives round its end",
          "[nmpc][follower][obstacle]") {
  auto keep_within = std::make_shared<const freespace::FreeSpace>(wall_across(), 0.5);
  const dubins::Pose weed{3.0, 0.0, 0.0};
  // Planned from beyond the wall's north end; the robot is then found at the origin.
  const std::vector tour{dubins::shortest_path({1.6, 4.5, 0.0}, weed, kRho_m)};
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  nmpc::FollowerSettings settings;
  settings.turning_radius_m = kRho_m;
  settings.keep_within = keep_within;
  settings.detour_min_radius_m = 0.33;
  nmpc::TourFollower follower(controller, tour, settings);
  (void)follower.update(std::vector{1.6, 4.5, 0.0}, 0.0);

  const std::vector pushed{0.0, 0.0, 0.0};
  const dubins::Pose robot{pushed[0], pushed[1], pushed[2]};
  for (int k = 0; k < 16; ++k) {  // the precondition: no single path does
    dubins::Pose end = weed;
    end.heading_rad = 2.0 * 3.141592653589793 * k / 16;
    REQUIRE_FALSE(keep_within->is_free(dubins::shortest_path(robot, end, kRho_m)));
  }
  const auto out = follower.update(pushed, 0.1);
  CHECK(out.event == nmpc::Event::kRejoin);
  CHECK(follower.detours_searched() == 1);
  CHECK(follower.detours_found() == 1);
  const dubins::Path& first = follower.current_path();
  CHECK(std::hypot(first.start.x_m - robot.x_m, first.start.y_m - robot.y_m) < 1e-9);
  CHECK(keep_within->is_free(first));
  CHECK(std::hypot(first.end().x_m - weed.x_m, first.end().y_m - weed.y_m) > 0.5);  // a joint, not the weed
  CHECK_FALSE(out.step.fallback);  // and the controller solves on the new path
}

TEST_CASE("without room to turn away, the follower searches no detour and leaves the robot to its constraints",
          "[nmpc][follower][obstacle]") {
  auto keep_within = std::make_shared<const freespace::FreeSpace>(wall_across(), 0.5);
  const dubins::Pose weed{3.0, 0.0, 0.0};
  const std::vector tour{dubins::shortest_path({1.6, 4.5, 0.0}, weed, kRho_m)};
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  nmpc::FollowerSettings settings;
  settings.turning_radius_m = kRho_m;
  settings.keep_within = keep_within;
  settings.detour_min_radius_m = 0.33;
  nmpc::TourFollower follower(controller, tour, settings);
  (void)follower.update(std::vector{1.6, 4.5, 0.0}, 0.0);
  // 0.32 m from the wall: less than the smallest disc a detour keeps.
  const auto out = follower.update(std::vector{1.18, 0.0, 0.0}, 0.1);
  CHECK(out.event == nmpc::Event::kRejoin);
  CHECK(follower.detours_searched() == 0);
}
