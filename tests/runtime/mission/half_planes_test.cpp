// The fence and polygon obstacles as the controller's half-planes: which
// planes a robot gets where, and a closed loop that keeps to them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "rumex/mission/drive.hpp"
#include "rumex/mission/half_planes.hpp"
#include "rumex/mission/metrics.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

double side(const nmpc::HalfPlane& h, mission::Point p) { return h.normal_x * p.x_m + h.normal_y * p.y_m - h.offset_m; }

// An L: the square [0, 10]^2 without its upper-right quarter [5, 10]^2.
mission::Field l_shaped_field() {
  mission::Field field;
  field.boundary = {{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
  return field;
}

}  // namespace

TEST_CASE("beside a fence edge the robot gets that edge, facing into the field") {
  const mission::HalfPlaneSource source(l_shaped_field());
  std::vector<nmpc::HalfPlane> planes;
  source.nearest({2.0, 0.5}, 1.5, 4, planes);  // the west edge, 2 m away, is out of reach
  REQUIRE(planes.size() == 1);
  CHECK(planes[0].normal_x == Approx(0.0).margin(1e-12));
  CHECK(planes[0].normal_y == Approx(1.0));
  CHECK(planes[0].offset_m == Approx(0.0).margin(1e-12));
  CHECK(side(planes[0], {2.0, 0.5}) == Approx(0.5));
}

TEST_CASE("at the L's inner corner one plane through the corner, facing the robot, keeps both edges") {
  const mission::HalfPlaneSource source(l_shaped_field());
  std::vector<nmpc::HalfPlane> planes;
  source.nearest({4.0, 4.0}, 2.0, 4, planes);
  REQUIRE(planes.size() == 1);  // both edges' nearest point is the corner: one plane
  CHECK(planes[0].normal_x == Approx(-std::sqrt(0.5)));
  CHECK(planes[0].normal_y == Approx(-std::sqrt(0.5)));
  CHECK(side(planes[0], {5.0, 5.0}) == Approx(0.0).margin(1e-12));
  CHECK(side(planes[0], {6.0, 6.0}) < 0.0);  // the cut-out quarter lies beyond it
}

TEST_CASE("a robot pushed outside the fence is kept to the field's side, not pushed further out") {
  const mission::HalfPlaneSource source(l_shaped_field());
  std::vector<nmpc::HalfPlane> planes;
  source.nearest({2.0, -0.1}, 2.0, 4, planes);
  REQUIRE(planes.size() == 1);
  CHECK(planes[0].normal_y == Approx(1.0));
  CHECK(side(planes[0], {2.0, 1.0}) > 0.0);
}

TEST_CASE("a non-convex obstacle's planes keep every point of it out, and leave its pocket open") {
  mission::Field field;
  // A U open to the north: its pocket, 1 m wide, is room enough for the robot.
  field.obstacles.push_back({"trough", {1.5, 1.0}, 1.8, {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}});
  const mission::HalfPlaneSource source(field);
  auto in_u = [](mission::Point q) { return q.y_m > 0 && q.y_m < 2 && q.x_m > 0 && q.x_m < 3 && !(q.y_m > 1 && q.x_m > 1 && q.x_m < 2); };
  std::vector<nmpc::HalfPlane> planes;
  for (const mission::Point robot : {mission::Point{4.0, 1.0}, mission::Point{1.5, 3.0}, mission::Point{-1.0, -1.0},
                                     mission::Point{1.5, 1.3}}) {
    INFO("robot at " << robot.x_m << ", " << robot.y_m);
    source.nearest(robot, 10.0, 16, planes);
    REQUIRE_FALSE(planes.empty());
    for (const nmpc::HalfPlane& h : planes) CHECK(side(h, robot) > 0.0);
    // Each point of the U lies beyond one of the planes at least.
    for (double x = 0.05; x < 3.0; x += 0.1)
      for (double y = 0.05; y < 2.0; y += 0.1)
        if (in_u({x, y}))
          CHECK(std::any_of(planes.begin(), planes.end(), [&](const nmpc::HalfPlane& h) { return side(h, {x, y}) <= 0.0; }));
  }
  // In the pocket, 0.3 m above the U's floor: the floor's plane first, and the
  // pocket's middle is open (the U's convex hull would have shut it).
  source.nearest({1.5, 1.3}, 10.0, 16, planes);
  CHECK(planes[0].normal_y == Approx(1.0));
  CHECK(side(planes[0], {1.5, 1.3}) == Approx(0.3));
  for (const nmpc::HalfPlane& h : planes) CHECK(side(h, {1.5, 1.7}) > 0.0);
}

TEST_CASE("the nearest features first, no more than the slots, none out of reach") {
  mission::Field field = l_shaped_field();
  field.obstacles.push_back({"box", {3.0, 3.0}, 0.71, {{2.5, 2.5}, {3.5, 2.5}, {3.5, 3.5}, {2.5, 3.5}}});
  const mission::HalfPlaneSource source(field);
  std::vector<nmpc::HalfPlane> planes;
  source.nearest({0.5, 0.4}, 10.0, 2, planes);
  REQUIRE(planes.size() == 2);
  CHECK(side(planes[0], {0.5, 0.4}) == Approx(0.4));  // the south edge, 0.4 m
  CHECK(side(planes[1], {0.5, 0.4}) == Approx(0.5));  // then the west edge
  source.nearest({2.0, 2.0}, 0.1, 4, planes);
  CHECK(planes.empty());
}

TEST_CASE("a weed closer to the fence than the robot's radius: the robot keeps the radius, gives the weed up, finishes",
          "[mission][fence][closed-loop]") {
  // The planner refuses such a weed; the controller's fence rows are the net
  // under whatever plan it is given. Standing on (4, 0.6) would put the
  // robot's disc 2 cm across the fence.
  mission::Field field;
  field.weeds = {{0.0, 1.0}, {4.0, 0.6}};
  field.boundary = {{-2.0, 0.32}, {6.0, 0.32}, {6.0, 3.0}, {-2.0, 3.0}};
  const mission::Tour tour = mission::tour_through({0, 1}, {{0.0, 1.0, 0.0}, {4.0, 0.6, 0.0}}, 0.55);
  mission::DriveSettings settings;
  settings.nmpc.time_budget_s = 0.0;
  settings.nmpc.robot_radius_m = 0.3;
  const mission::Drive drive = mission::drive_tour(unicycle_nlp, field, tour, settings);
  REQUIRE(drive.result.finished);
  double lowest_y = INFINITY;
  for (const auto& row : drive.result.log) lowest_y = std::min(lowest_y, row.state[1]);
  INFO("lowest y " << lowest_y << " (the plan ends at 0.6, the fence less the radius is 0.62)");
  CHECK(lowest_y >= 0.62 - 1e-3);  // to a millimetre of motion between samples
  CHECK(drive.result.solver_failures == 0);
  REQUIRE(drive.result.visits.size() == 2);
  CHECK_FALSE(drive.result.visits[0].missed);  // the start, on the first weed
  CHECK(drive.result.visits[1].missed);
}
