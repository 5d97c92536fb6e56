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
const dubins::Pose kWeed{3.0, 0.0, 0.0};

// A wall 6 m long across the way from the origin to the weed at (3, 0).
freespace::FieldShapes wall_across() {
  freespace::FieldShapes shapes;
  shapes.polygons.push_back(freespace::Polygon{{{1.5, -3.0}, {1.7, -3.0}, {1.7, 3.0}, {1.5, 3.0}}});
  return shapes;
}

// A follower on its way to the weed, one sample into its segment; the
// robot is then found elsewhere.
struct Scene {
  std::shared_ptr<const freespace::FreeSpace> keep_within;
  nmpc::NmpcController controller{unicycle_nlp, test::untimed()};
  nmpc::TourFollower follower;

  Scene(const freespace::FieldShapes& shapes, const dubins::Pose& planned_from)
      : keep_within(std::make_shared<const freespace::FreeSpace>(shapes, 0.5)),
        follower(controller, {dubins::shortest_path(planned_from, kWeed, kRho_m)}, settings()) {
    (void)follower.update(std::vector{planned_from.x_m, planned_from.y_m, planned_from.heading_rad}, 0.0);
  }

  nmpc::FollowerSettings settings() const {
    nmpc::FollowerSettings s;
    s.turning_radius_m = kRho_m;
    s.keep_within = keep_within;
    s.detour_min_radius_m = 0.33;
    return s;
  }
};

}  // namespace

TEST_CASE("pushed to where every Dubins path to the weed runs into a wall, the follower drives round its end",
          "[nmpc][follower][obstacle]") {
  Scene scene(wall_across(), {1.6, 4.5, 0.0});  // planned from beyond the wall's north end
  const std::vector pushed{0.0, 0.0, 0.0};
  const dubins::Pose robot{pushed[0], pushed[1], pushed[2]};
  for (int k = 0; k < 16; ++k) {  // the precondition: no single path does
    dubins::Pose end = kWeed;
    end.heading_rad = 2.0 * 3.141592653589793 * k / 16;
    REQUIRE_FALSE(scene.keep_within->is_free(dubins::shortest_path(robot, end, kRho_m)));
  }
  const auto out = scene.follower.update(pushed, 0.1);
  CHECK(out.event == nmpc::Event::kRejoin);
  CHECK(scene.follower.detours_searched() == 1);
  CHECK(scene.follower.detours_found() == 1);
  const dubins::Path& first = scene.follower.current_path();
  CHECK(std::hypot(first.start.x_m - robot.x_m, first.start.y_m - robot.y_m) < 1e-9);
  CHECK(scene.keep_within->is_free(first));
  CHECK(std::hypot(first.end().x_m - kWeed.x_m, first.end().y_m - kWeed.y_m) > 0.5);  // a joint, not the weed
  CHECK_FALSE(out.step.fallback);  // and the controller solves on the new path
}

TEST_CASE("without room to turn away, the follower searches no detour and leaves the robot to its constraints",
          "[nmpc][follower][obstacle]") {
  Scene scene(wall_across(), {1.6, 4.5, 0.0});
  // 0.32 m from the wall: less than the smallest disc a detour keeps.
  const auto out = scene.follower.update(std::vector{1.18, 0.0, 0.0}, 0.1);
  CHECK(out.event == nmpc::Event::kRejoin);
  CHECK(scene.follower.detours_searched() == 0);
}

TEST_CASE("in a corridor that narrows below the follower's margin, it takes the path that keeps the least margin",
          "[nmpc][follower][obstacle]") {
  // Walls 0.45 m either side of the robot, 0.40 m from x = 1 on: no detour
  // keeps the room the robot has (0.44 m), the straight path keeps 0.40 m.
  freespace::FieldShapes corridor;
  for (const double side : {1.0, -1.0}) {
    corridor.polygons.push_back(freespace::Polygon{{{-2.0, side * 0.45}, {1.0, side * 0.45}, {1.0, side * 1.45}, {-2.0, side * 1.45}}});
    corridor.polygons.push_back(freespace::Polygon{{{1.0, side * 0.40}, {4.0, side * 0.40}, {4.0, side * 1.40}, {1.0, side * 1.40}}});
  }
  Scene scene(corridor, {-1.5, 0.0, 0.0});
  const auto out = scene.follower.update(std::vector{0.0, 0.0, 0.0}, 0.1);
  CHECK(out.event == nmpc::Event::kRejoin);
  CHECK(scene.follower.detours_searched() == 1);  // for the room the robot has: none
  CHECK(scene.follower.detours_found() == 0);
  const dubins::Path& path = scene.follower.current_path();
  CHECK(path.length_m() == Approx(3.0).epsilon(1e-9));  // straight on to the weed
  CHECK_FALSE(scene.keep_within->is_free(path));
  CHECK(freespace::FreeSpace(corridor, 0.33).is_free(path));
}
