// Detours by example: around a post and a shed, through a gap in a row of
// trees, round the inner corner of an L-shaped fence, and none to a goal
// walled in.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "rumex/detour/detour.hpp"

using namespace rumex::detour;
using rumex::dubins::Path;
using rumex::dubins::Pose;
using rumex::freespace::Circle;
using rumex::freespace::FieldShapes;
using rumex::freespace::FreeSpace;
using rumex::freespace::Polygon;
constexpr double kPi = std::numbers::pi;

namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

bool same_pose(const Pose& a, const Pose& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) < 1e-9 &&
         std::fabs(rumex::dubins::wrap_angle(a.heading_rad - b.heading_rad)) < 1e-9;
}

// What every found detour must be: free by the exact check, from `from` to
// `to` without a jump between its paths, its length their sum, and no
// shorter than the plain Dubins path.
void check_detour(const FreeSpace& space, const Detour& detour, const Pose& from, const Pose& to, double rho_m) {
  REQUIRE(detour.found());
  REQUIRE_FALSE(detour.paths.empty());
  CHECK(same_pose(detour.paths.front().start, from));
  CHECK(same_pose(detour.paths.back().end(), to));
  double sum_m = 0.0;
  for (std::size_t i = 0; i < detour.paths.size(); ++i) {
    CHECK(space.is_free(detour.paths[i]));
    CHECK(detour.paths[i].turning_radius_m == rho_m);
    if (i > 0) CHECK(same_pose(detour.paths[i - 1].end(), detour.paths[i].start));
    sum_m += detour.paths[i].length_m();
  }
  CHECK(detour.length_m == Approx(sum_m).epsilon(1e-12));
  CHECK(detour.length_m >= rumex::dubins::shortest_path(from, to, rho_m).length_m() - 1e-9);
}

// The shortest way for a point with no turning limit from (-d, 0) to (d, 0)
// past a disc of radius R about the origin: two tangents and the arc between.
double around_disc_m(double d_m, double radius_m) {
  const double tangent_angle = std::acos(radius_m / d_m);
  return 2.0 * std::sqrt(d_m * d_m - radius_m * radius_m) + radius_m * (kPi - 2.0 * tangent_angle);
}

}  // namespace

TEST_CASE("when the plain Dubins path is free the detour is that path, bit for bit", "[detour]") {
  const FreeSpace space(FieldShapes{{}, {Circle{{5.0, 3.0}, 1.0}}, {}}, 0.3);
  const Pose from{0.0, 0.0, 0.0}, to{10.0, 0.0, 0.0};
  const Detour detour = find_detour(space, from, to, 0.5);
  const Path plain = rumex::dubins::shortest_path(from, to, 0.5);
  REQUIRE(detour.found());
  REQUIRE(detour.paths.size() == 1);
  CHECK(detour.paths[0].word == plain.word);
  for (int i = 0; i < 3; ++i) {
    CHECK(detour.paths[0].pieces[i].curvature_per_m == plain.pieces[i].curvature_per_m);
    CHECK(detour.paths[0].pieces[i].length_m == plain.pieces[i].length_m);
  }
  CHECK(detour.length_m == plain.length_m());
  CHECK(detour.expansions == 0);
}

TEST_CASE("a detour goes round a post in the way, a little longer than a point's shortest way round it",
          "[detour]") {
  const double robot_radius_m = 0.3, rho_m = 0.5;
  const FreeSpace space(FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}}, {}}, robot_radius_m);
  const Pose from{-5.0, 0.0, 0.0}, to{5.0, 0.0, 0.0};
  const Detour detour = find_detour(space, from, to, rho_m);
  check_detour(space, detour, from, to, rho_m);
  // No path can beat the tangent-arc-tangent of a point; turning at rho
  // from headings along the axis costs a few percent more.
  const double bound_m = around_disc_m(5.0, 1.0 + robot_radius_m);
  CHECK(detour.length_m >= bound_m);
  CHECK(detour.length_m <= 1.05 * bound_m);
}

TEST_CASE("a detour goes round a shed (a rectangle) in the way", "[detour]") {
  const double rho_m = 0.5;
  const FreeSpace space(FieldShapes{{}, {}, {rectangle(-1.0, -1.5, 1.0, 1.0)}}, 0.3);
  const Pose from{-5.0, 0.0, 0.0}, to{5.0, 0.0, 0.0};
  const Detour detour = find_detour(space, from, to, rho_m);
  check_detour(space, detour, from, to, rho_m);
  // Round the shorter side (y = 1 + 0.3, not -1.5 - 0.3): the path's top stays near y = 1.3.
  double highest_m = -10.0;
  for (const Path& p : detour.paths)
    for (const Pose& q : rumex::dubins::sample(p, 0.01)) highest_m = std::max(highest_m, q.y_m);
  CHECK(highest_m > 1.3 - 1e-6);
  CHECK(highest_m < 1.6);
  // Straight past the corners at (+-1, 1.3), each 4 m away across 1.3 m: at least 2 hypot(4, 1.3) + 2.
  CHECK(detour.length_m >= 2.0 * std::hypot(4.0, 1.3) + 2.0);
  CHECK(detour.length_m <= 1.03 * (2.0 * std::hypot(4.0, 1.3) + 2.0));
}

TEST_CASE("a detour goes through the gap between two trees of a row, not round the row", "[detour]") {
  // Trunks of 0.3 m every 2 m along y = 0 from x = -20 to 20: a 0.8 m gap
  // for the centre of a 0.3 m robot, and one trunk right in the plain path.
  FieldShapes shapes;
  for (int i = -10; i <= 10; ++i) shapes.circles.push_back(Circle{{2.0 * i, 0.0}, 0.3});
  const double rho_m = 0.5;
  const FreeSpace space(shapes, 0.3);
  const Pose from{0.0, -3.0, kPi / 2.0}, to{0.0, 3.0, kPi / 2.0};
  REQUIRE_FALSE(space.is_free(rumex::dubins::shortest_path(from, to, rho_m)));
  const Detour detour = find_detour(space, from, to, rho_m);
  check_detour(space, detour, from, to, rho_m);
  CHECK(detour.length_m < 6.0 + 2.0);  // round the row's end would be over 40 m
}

TEST_CASE("inside an L-shaped fence a detour goes round the inner corner, not across it", "[detour]") {
  // The fence's north-east quarter is cut away; the inner corner is (8, 8).
  const Polygon fence{{{0.0, 0.0}, {20.0, 0.0}, {20.0, 8.0}, {8.0, 8.0}, {8.0, 20.0}, {0.0, 20.0}}};
  const double rho_m = 1.0;
  const FreeSpace space(FieldShapes{fence, {}, {}}, 0.4);
  const Pose from{16.0, 5.0, 0.5 * kPi}, to{5.0, 16.0, 0.0};
  REQUIRE_FALSE(space.is_free(rumex::dubins::shortest_path(from, to, rho_m)));
  const Detour detour = find_detour(space, from, to, rho_m);
  check_detour(space, detour, from, to, rho_m);
  // Left of (8 - 0.4, 8 - 0.4) as seen going round: at least the two legs to the corner's clearance point.
  CHECK(detour.length_m >= std::hypot(16.0 - 7.6, 5.0 - 7.6) + std::hypot(7.6 - 5.0, 16.0 - 7.6));
  CHECK(detour.length_m < 40.0);
}

TEST_CASE("a goal walled in is reported unreachable, and so is a pose by the fence facing away from any way in",
          "[detour]") {
  // A 10 m field; the goal stands in a pen of four walls that meet at the corners.
  const Polygon fence = rectangle(0.0, 0.0, 10.0, 10.0);
  const FreeSpace space(FieldShapes{fence,
                                    {},
                                    {rectangle(5.0, 5.0, 9.0, 5.2), rectangle(5.0, 8.8, 9.0, 9.0),
                                     rectangle(5.0, 5.0, 5.2, 9.0), rectangle(8.8, 5.0, 9.0, 9.0)}},
                        0.3);
  const Pose from{2.0, 2.0, 0.0}, to{7.0, 7.0, 0.0};
  SearchLimits coarse;
  coarse.cell_size_m = 0.25;
  coarse.heading_bins = 16;
  const Detour detour = find_detour(space, from, to, 0.5, coarse);
  CHECK(detour.status == DetourStatus::kUnreachable);
  CHECK_FALSE(detour.found());
  CHECK(detour.paths.empty());
  CHECK(std::isinf(detour.length_m));

  SearchLimits few = coarse;
  few.max_expansions = 100;
  CHECK(find_detour(space, from, to, 0.5, few).status == DetourStatus::kLimitReached);

  // 0.6 m from the fence, heading up and to the left: every way in with a 0.5 m radius dips under y = 0.3.
  const Detour by_fence = find_detour(space, Pose{2.0, 2.0, 0.0}, Pose{3.85, 0.6, 1.88}, 0.5);
  CHECK(by_fence.status == DetourStatus::kUnreachable);
  CHECK(by_fence.expansions == 0);
}

TEST_CASE("a start or goal where the robot cannot stand is reported as such", "[detour]") {
  const FreeSpace space(FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}}, {}}, 0.3);
  CHECK(find_detour(space, Pose{0.5, 0.0, 0.0}, Pose{5.0, 0.0, 0.0}, 0.5).status == DetourStatus::kStartBlocked);
  CHECK(find_detour(space, Pose{-5.0, 0.0, 0.0}, Pose{1.2, 0.0, 0.0}, 0.5).status == DetourStatus::kGoalBlocked);
  CHECK(std::string(to_string(DetourStatus::kGoalBlocked)) == "goal pose blocked");
}

TEST_CASE("bad radii and limits are rejected", "[detour]") {
  const FreeSpace space(FieldShapes{}, 0.3);
  CHECK_THROWS_AS(find_detour(space, Pose{}, Pose{1.0, 0.0, 0.0}, 0.0), std::invalid_argument);
  SearchLimits limits;
  limits.heading_bins = 4;
  CHECK_THROWS_AS(find_detour(space, Pose{}, Pose{1.0, 0.0, 0.0}, 0.5, limits), std::invalid_argument);
  limits = {};
  limits.cell_size_m = -1.0;
  CHECK_THROWS_AS(find_detour(space, Pose{}, Pose{1.0, 0.0, 0.0}, 0.5, limits), std::invalid_argument);
  limits = {};
  limits.heuristic_weight = 0.9;
  CHECK_THROWS_AS(find_detour(space, Pose{}, Pose{1.0, 0.0, 0.0}, 0.5, limits), std::invalid_argument);
  limits = {};
  limits.cell_size_rho = 0.0;
  CHECK_THROWS_AS(find_detour(space, Pose{}, Pose{1.0, 0.0, 0.0}, 0.5, limits), std::invalid_argument);
}
