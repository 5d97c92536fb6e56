// FreeSpace by example: tangency at exactly the robot radius, straight runs
// into obstacles, a fence notch that 5 cm samples step over, and bad inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "rumex/freespace/free_space.hpp"

using namespace rumex::freespace;
using rumex::dubins::Path;
using rumex::dubins::Piece;
using rumex::dubins::Pose;
constexpr double kPi = std::numbers::pi;

namespace {

Path straight_path(Pose from, double length_m) {
  Path path;
  path.start = from;
  path.pieces = {Piece{0.0, length_m}, Piece{0.0, 0.0}, Piece{0.0, 0.0}};
  return path;
}

Polygon square(double x0, double y0, double x1, double y1) { return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

}  // namespace

TEST_CASE("a straight run towards a square obstacle touches it a robot radius before its edge", "[freespace]") {
  const FreeSpace space(FieldShapes{{}, {}, {square(3.0, -1.0, 4.0, 1.0)}}, 0.5);
  const auto contact = space.first_contact(straight_path(Pose{0.0, 0.0, 0.0}, 10.0));
  REQUIRE(contact);
  CHECK(contact->arc_length_m == Approx(2.5).margin(1e-9));
  CHECK(contact->feature == Feature::kPolygon);
  CHECK(contact->index == 0);
  CHECK_FALSE(space.is_free(straight_path(Pose{0.0, 0.0, 0.0}, 10.0)));
  // Stopping short of the contact is free.
  CHECK(space.is_free(straight_path(Pose{0.0, 0.0, 0.0}, 2.4)));
  CHECK(space.clearance_m(straight_path(Pose{0.0, 0.0, 0.0}, 2.4)) == Approx(0.1).margin(1e-12));
}

TEST_CASE("an arc tangent to a circle obstacle at exactly the robot radius is free, a micrometre closer is not",
          "[freespace]") {
  // A left half circle of radius 2 about the origin from (2, 0); a post of
  // radius 0.25 at (0, 2.75 + d): its gap to the arc is 0.5 + d.
  const double r = 0.5;
  Path path;
  path.start = Pose{2.0, 0.0, kPi / 2.0};
  path.pieces = {Piece{0.5, 2.0 * kPi}, Piece{0.0, 0.0}, Piece{0.0, 0.0}};
  const auto space_with_gap = [&](double d) {
    return FreeSpace(FieldShapes{{}, {Circle{{0.0, 2.75 + d}, 0.25}}, {}}, r);
  };
  CHECK(space_with_gap(0.0).is_free(path));
  CHECK(std::fabs(space_with_gap(0.0).clearance_m(path)) < 1e-12);
  const auto contact = space_with_gap(-1e-6).first_contact(path);
  REQUIRE(contact);
  CHECK(contact->feature == Feature::kCircle);
  // The contact is at the top of the circle, a quarter turn in.
  CHECK(contact->arc_length_m == Approx(kPi).margin(1e-2));
}

TEST_CASE("a straight run along a fence edge at exactly the robot radius is free", "[freespace]") {
  const FreeSpace space(FieldShapes{square(0.0, 0.0, 10.0, 10.0), {}, {}}, 0.5);
  CHECK(space.is_free(straight_path(Pose{0.5, 0.5, 0.0}, 9.0)));
  CHECK(space.clearance_m(straight_path(Pose{0.5, 0.5, 0.0}, 9.0)) == Approx(0.0).margin(1e-12));
  // Slightly nearer the fence: contact at the start, with the bottom edge (edge 0).
  const auto contact = space.first_contact(straight_path(Pose{1.0, 0.4999, 0.0}, 5.0));
  REQUIRE(contact);
  CHECK(contact->arc_length_m == 0.0);
  CHECK(contact->feature == Feature::kBoundary);
  CHECK(contact->index == 0);
  // Running into the right edge (edge 1) from inside.
  const auto ahead = space.first_contact(straight_path(Pose{5.0, 5.0, 0.0}, 10.0));
  REQUIRE(ahead);
  CHECK(ahead->arc_length_m == Approx(4.5).margin(1e-9));
  CHECK(ahead->index == 1);
}

TEST_CASE("a fence notch that 5 cm samples step over is caught by the exact check", "[freespace]") {
  // A 10 m square with a narrow notch cut in from the top down to (5, 1).
  const Polygon fence{{{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {5.01, 10.0}, {5.0, 1.0}, {4.99, 10.0}, {0.0, 10.0}}};
  const double r = 0.2;
  const FreeSpace space(FieldShapes{fence, {}, {}}, r);
  // Along y = 0.801 the disc reaches the notch's tip only where |x - 5| < 0.02:
  // the robot leaves the fence less its radius and comes back within 4 cm.
  const Path path = straight_path(Pose{1.025, 0.801, 0.0}, 7.95);
  bool sampled_free = true;
  for (const Pose& p : rumex::dubins::sample(path, 0.05)) sampled_free &= space.clearance_m(Point{p.x_m, p.y_m}) >= 0.0;
  CHECK(sampled_free);  // the samples at x = 4.975 and 5.025 are both clear
  const auto contact = space.first_contact(path);
  REQUIRE(contact);
  CHECK(contact->feature == Feature::kBoundary);
  CHECK((contact->index == 3 || contact->index == 4));  // the two edges of the notch share its tip
  CHECK(contact->arc_length_m == Approx(5.0 - std::sqrt(r * r - 0.199 * 0.199) - 1.025).margin(1e-6));
  CHECK(space.clearance_m(path) == Approx(-0.001).margin(1e-9));

  // A point robot crossing the notch where it is 1 cm wide: out of the field and back between two samples.
  const FreeSpace point_robot(FieldShapes{fence, {}, {}}, 0.0);
  const Path across = straight_path(Pose{1.025, 5.5, 0.0}, 7.95);
  bool point_sampled_free = true;
  for (const Pose& p : rumex::dubins::sample(across, 0.05))
    point_sampled_free &= point_robot.clearance_m(Point{p.x_m, p.y_m}) >= 0.0;
  CHECK(point_sampled_free);
  const auto crossing = point_robot.first_contact(across);
  REQUIRE(crossing);
  CHECK(crossing->index == 4);  // the notch's west edge, from its tip up to (4.99, 10)
  CHECK(crossing->arc_length_m == Approx(5.0 - 0.01 * 4.5 / 9.0 - 1.025).margin(1e-8));
}

TEST_CASE("a start inside an obstacle or outside the fence is a contact at arc length 0", "[freespace]") {
  const FreeSpace space(
      FieldShapes{square(0.0, 0.0, 20.0, 20.0), {Circle{{15.0, 15.0}, 1.0}}, {square(4.0, 4.0, 8.0, 8.0)}}, 0.3);
  const auto in_polygon = space.first_contact(straight_path(Pose{6.0, 6.0, 0.0}, 0.5));
  REQUIRE(in_polygon);
  CHECK(in_polygon->arc_length_m == 0.0);
  CHECK(in_polygon->feature == Feature::kPolygon);
  const auto in_circle = space.first_contact(straight_path(Pose{15.0, 15.2, 0.0}, 0.1));
  REQUIRE(in_circle);
  CHECK(in_circle->feature == Feature::kCircle);
  const auto outside = space.first_contact(straight_path(Pose{25.0, 10.0, kPi}, 1.0));
  REQUIRE(outside);
  CHECK(outside->feature == Feature::kBoundary);
  CHECK(outside->index == 1);  // the nearest edge, x = 20
  CHECK(space.clearance_m(Point{25.0, 10.0}) == Approx(-5.3));
  CHECK(space.clearance_m(Point{6.0, 6.0}) == Approx(-2.3));
  CHECK(space.clearance_m(Point{10.0, 2.0}) == Approx(1.7));
}

TEST_CASE("a path's first contact is the first of its pieces' contacts, offset by the pieces before",
          "[freespace]") {
  const FreeSpace space(FieldShapes{{}, {Circle{{2.8, 4.0}, 0.5}}, {}}, 0.4);
  // A left quarter of radius 2 about (0, 2) from the origin to (2, 2), then 5 m straight up past the circle.
  Path path;
  path.start = Pose{0.0, 0.0, 0.0};
  path.pieces = {Piece{0.5, kPi}, Piece{0.0, 5.0}, Piece{0.0, 0.0}};
  const auto whole = space.first_contact(path);
  const Pose second_start = rumex::dubins::advance(path.start, 0.5, kPi);
  const auto second = space.first_contact(second_start, path.pieces[1]);
  REQUIRE(whole);
  REQUIRE(second);
  CHECK_FALSE(space.first_contact(path.start, path.pieces[0]));
  CHECK(whole->arc_length_m == Approx(kPi + second->arc_length_m).margin(1e-12));
  // Along x = 2 the disc of 0.5 + 0.4 about (2.8, 4) begins at y = 4 - sqrt(0.81 - 0.64).
  CHECK(second->feature == Feature::kCircle);
  CHECK(second->arc_length_m == Approx(2.0 - std::sqrt(0.81 - 0.64)).margin(1e-8));
}

TEST_CASE("zero-length pieces and an empty field", "[freespace]") {
  const FreeSpace empty(FieldShapes{}, 0.5);
  CHECK(empty.is_free(straight_path(Pose{1e3, -1e3, 1.0}, 100.0)));
  CHECK(empty.clearance_m(Point{0.0, 0.0}) == std::numeric_limits<double>::infinity());
  const FreeSpace space(FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}}, {}}, 0.5);
  CHECK(space.is_free(straight_path(Pose{1.6, 0.0, 0.0}, 0.0)));
  CHECK_FALSE(space.is_free(straight_path(Pose{1.4, 0.0, 0.0}, 0.0)));
}

TEST_CASE("bad inputs are refused with the shape and the field named", "[freespace]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{}, -0.1), Catch::Contains("robot_radius_m"));
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{}, nan), Catch::Contains("robot_radius_m"));
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{Polygon{{{0.0, 0.0}, {1.0, 0.0}}}, {}, {}}, 0.5),
                    Catch::Contains("boundary") && Catch::Contains("at least 3"));
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}, Circle{{0.0, 0.0}, -1.0}}, {}}, 0.5),
                    Catch::Contains("circle obstacle 1") && Catch::Contains("radius_m is negative"));
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{{}, {Circle{{nan, 0.0}, 1.0}}, {}}, 0.5),
                    Catch::Contains("circle obstacle 0 centre") && Catch::Contains("x_m"));
  Polygon bad = square(0.0, 0.0, 1.0, 1.0);
  bad.corners[2].y_m = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{{}, {}, {square(0.0, 0.0, 1.0, 1.0), bad}}, 0.5),
                    Catch::Contains("polygon obstacle 1 corner 2") && Catch::Contains("y_m"));
  CHECK_THROWS_WITH(FreeSpace(FieldShapes{}, 0.5, IndexOptions{true, -1.0}), Catch::Contains("cell_size_m"));
  const FreeSpace space(FieldShapes{}, 0.5);
  CHECK_THROWS_AS(space.is_free(straight_path(Pose{nan, 0.0, 0.0}, 1.0)), std::invalid_argument);
  CHECK_THROWS_AS(space.is_free(straight_path(Pose{0.0, 0.0, 0.0}, -1.0)), std::invalid_argument);
}
