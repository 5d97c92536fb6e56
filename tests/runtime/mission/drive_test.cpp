// The mission layer's drive: an obstacle right on the planned path is passed
// through a via point beside it, with the robot's clearance, and every weed is
// still reached.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "rumex/mission/drive.hpp"
#include "rumex/mission/metrics.hpp"
#include "../../support/fixed_tour.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

TEST_CASE("an obstacle on the path: a detour beside it, clearance kept, every weed reached", "[mission][obstacle]") {
  mission::Field field;
  field.weeds = {{0.0, 0.0}, {5.0, 0.0}, {5.0, 3.0}};
  field.obstacles.push_back({"stone", {2.5, 0.05}, 0.3, {}});  // on the straight from weed 0 to weed 1
  const std::vector<dubins::Pose> stops{{0.0, 0.0, 0.0}, {5.0, 0.0, 1.5708}, {5.0, 3.0, 3.1416}};
  const mission::Tour tour = mission::tour_through({0, 1, 2}, stops, 0.55);

  mission::PlannedTour planned;
  planned.tour = tour;
  mission::check_against_field(field, 0.3, planned);
  REQUIRE_FALSE(planned.through_obstacles.empty());  // the plan does run through it

  mission::DriveSettings settings;
  settings.nmpc.time_budget_s = 0.0;
  settings.nmpc.robot_radius_m = 0.3;
  const mission::Drive drive = mission::drive_tour(unicycle_nlp, field, tour, settings);
  CHECK(std::count(drive.weed_of_segment.begin(), drive.weed_of_segment.end(), -1) == 1);  // one via point
  REQUIRE(drive.result.finished);
  const auto metrics = mission::measure(field, planned, mission::reference_lengths(field), drive,
                                        mission::input_limits(unicycle_nlp, settings.tuning), 0.05, 0.3);
  CHECK(metrics.weeds_reached == 3);
  CHECK(metrics.constraint_violations == 0);
  CHECK(metrics.solver_failures == 0);
  double closest = INFINITY;
  for (const auto& row : drive.result.log)
    closest = std::min(closest, std::hypot(row.state[0] - 2.5, row.state[1] - 0.05) - 0.3);
  INFO("closest approach to the stone's edge: " << closest << " m");
  CHECK(closest >= 0.3 - 1e-3);  // the robot's radius, to a millimetre of inter-sample motion
}

TEST_CASE("the ten-weed test tour with a circle obstacle on its first straight: passed with clearance, all weeds",
          "[mission][obstacle][closed-loop]") {
  // The fixed tour as an open path from the robot's start: the same segments.
  const auto segments = test::fixed_tour();
  mission::Field field;
  std::vector<int> order;
  std::vector<dubins::Pose> stops;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const dubins::Pose end = segments[i].end();
    field.weeds.push_back({end.x_m, end.y_m});
    order.push_back(static_cast<int>(i));
    stops.push_back(end);
  }
  const mission::Tour tour = mission::tour_through(order, stops, test::kTourRadius, segments[0].pose_at(0.0));
  for (std::size_t i = 0; i < segments.size(); ++i)
    REQUIRE(tour.segments[i].length_m() == Approx(segments[i].length_m()).epsilon(1e-12));
  const mission::Point stone{1.0, 0.0};  // dead centre on the straight from the start to weed 0
  field.obstacles.push_back({"stone", stone, 0.2, {}});

  mission::DriveSettings settings;
  settings.nmpc.time_budget_s = 0.0;
  settings.nmpc.robot_radius_m = 0.3;
  settings.turning_radius_m = test::kTourRadius;
  const mission::Drive drive = mission::drive_tour(unicycle_nlp, field, tour, settings);
  REQUIRE(drive.result.finished);
  mission::PlannedTour planned;
  planned.tour = tour;
  const auto metrics = mission::measure(field, planned, mission::reference_lengths(field), drive,
                                        mission::input_limits(unicycle_nlp, settings.tuning), 0.05, 0.3);
  CHECK(metrics.weeds_reached == 10);
  REQUIRE(metrics.max_final_error_m.has_value());
  CHECK(*metrics.max_final_error_m <= 0.05);
  CHECK(metrics.constraint_violations == 0);
  CHECK(metrics.solver_failures == 0);
  double closest = INFINITY;
  for (const auto& row : drive.result.log)
    closest = std::min(closest, std::hypot(row.state[0] - stone.x_m, row.state[1] - stone.y_m) - 0.2);
  INFO("closest approach to the stone's edge: " << closest << " m");
  CHECK(closest >= 0.3 - 1e-3);
}

TEST_CASE("a wall between weeds: the plan goes round it, the checks find nothing, the drive follows the detour",
          "[mission][obstacle][closed-loop]") {
  mission::Field field;
  field.weeds = {{0.0, 0.0}, {6.0, 0.0}, {3.0, 4.0}};
  // A 0.4 m x 3 m wall across the straight from weed 0 to weed 1.
  field.obstacles.push_back(mission::obstacle_around("wall", {{2.8, -1.5}, {3.2, -1.5}, {3.2, 1.5}, {2.8, 1.5}}));
  field.boundary = {{-3.0, -4.0}, {9.0, -4.0}, {9.0, 7.0}, {-3.0, 7.0}};
  mission::PlanSettings settings;
  settings.planner.turning_radius_m = 0.55;
  settings.planner.headings = 8;
  settings.planner.time_limit_s = 60.0;  // rounds, not time, end the search
  const mission::PlannedTour planned = mission::plan_field(field, mission::Method::kCoupled, settings, 0.3);
  INFO("tour length " << planned.tour.length_m << " m");
  CHECK(planned.through_obstacles.empty());
  CHECK(planned.outside_fence.empty());
  double driven = 0.0;
  for (const dubins::Path& p : planned.tour.driven_paths()) driven += p.length_m();
  CHECK(planned.tour.length_m == Approx(driven));

  mission::DriveSettings drive_settings;
  drive_settings.nmpc.time_budget_s = 0.0;
  drive_settings.nmpc.robot_radius_m = 0.3;
  drive_settings.closed = true;
  const mission::Drive drive = mission::drive_tour(unicycle_nlp, field, planned.tour, drive_settings);
  REQUIRE(drive.result.finished);
  const auto metrics = mission::measure(field, planned, mission::reference_lengths(field), drive,
                                        mission::input_limits(unicycle_nlp, drive_settings.tuning), 0.05, 0.3);
  CHECK(metrics.weeds_reached == 3);
  CHECK(metrics.samples_in_obstacles == 0);
  CHECK(metrics.samples_outside_fence == 0);
  CHECK(metrics.solver_failures == 0);
  CHECK(metrics.constraint_violations == 0);
}
