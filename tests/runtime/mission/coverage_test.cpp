// The coverage grid: what a forward camera has seen of a field, cell by cell.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "rumex/mission/coverage.hpp"

using namespace rumex;
using mission::Point;

TEST_CASE("a forward camera sees the cells in its range and field of view, each once", "[mission][coverage]") {
  // A 4 m x 4 m square of 0.5 m cells: 64 of them.
  mission::CoverageGrid grid({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}}, 0.5);
  REQUIRE(grid.cells() == 64);
  CHECK(grid.unseen() == 64);
  CHECK(grid.seen_fraction() == 0.0);

  // From the middle of the left edge, looking along +x, 3 m, 120 degrees.
  const mission::Camera camera{3.0, 2.0 * std::numbers::pi / 3.0};
  grid.see({0.0, 2.0, 0.0}, camera);
  CHECK(grid.seen({1.25, 2.25}));   // ahead
  CHECK(grid.seen({2.75, 2.25}));   // 2.76 m ahead: in range
  CHECK_FALSE(grid.seen({3.75, 2.25}));  // 3.76 m: beyond it
  CHECK_FALSE(grid.seen({0.25, 0.25}));  // 82 degrees to the right: outside the view
  CHECK(grid.seen({1.25, 0.25}));   // 55 degrees
  const int unseen = grid.unseen();
  CHECK(unseen < 64);
  CHECK(unseen > 0);
  grid.see({0.0, 2.0, 0.0}, camera);  // the same view again marks nothing new
  CHECK(grid.unseen() == unseen);
  CHECK(grid.seen_fraction() == Approx(1.0 - unseen / 64.0));

  // The nearest unseen cell to a point, among those wanted.
  const auto nearest = grid.nearest_unseen({0.0, 0.0}, nullptr);
  REQUIRE(nearest);
  CHECK(nearest->x_m == 0.25);
  CHECK(nearest->y_m == 0.25);
  const auto right_half = grid.nearest_unseen({0.0, 0.0}, [](const Point& p) { return p.x_m > 2.0; });
  REQUIRE(right_half);
  CHECK(right_half->x_m > 2.0);
  CHECK_FALSE(grid.nearest_unseen({0.0, 0.0}, [](const Point&) { return false; }));

  // Looked at from the far side and from the corners: everything seen.
  for (const auto& pose : {rumex::dubins::Pose{4.0, 2.0, std::numbers::pi}, rumex::dubins::Pose{2.0, 0.0, 0.5 * std::numbers::pi},
                           rumex::dubins::Pose{2.0, 4.0, -0.5 * std::numbers::pi}})
    grid.see(pose, camera);
  for (const auto& pose : {rumex::dubins::Pose{0.0, 0.0, 0.78}, rumex::dubins::Pose{4.0, 4.0, -2.36},
                           rumex::dubins::Pose{4.0, 0.0, 2.36}, rumex::dubins::Pose{0.0, 4.0, -0.78}})
    grid.see(pose, camera);
  CHECK(grid.unseen() == 0);
  CHECK(grid.seen_fraction() == 1.0);
  CHECK_FALSE(grid.nearest_unseen({0.0, 0.0}, nullptr));
  CHECK_FALSE(grid.seen({10.0, 10.0}));  // outside the grid
}

TEST_CASE("only the cells inside the region count: an L-shaped fence", "[mission][coverage]") {
  // 4 x 4 less its upper right 2 x 2: 48 cells of 0.5 m.
  mission::CoverageGrid grid({{0.0, 0.0}, {4.0, 0.0}, {4.0, 2.0}, {2.0, 2.0}, {2.0, 4.0}, {0.0, 4.0}}, 0.5);
  CHECK(grid.cells() == 48);
}

TEST_CASE("a coverage grid refuses a region or a cell it cannot be built from", "[mission][coverage][errors]") {
  CHECK_THROWS_WITH(mission::CoverageGrid({{0.0, 0.0}, {1.0, 0.0}}, 0.5), Catch::Contains("at least 3 corners"));
  CHECK_THROWS_WITH(mission::CoverageGrid({{0.0, 0.0}, {1.0, 0.0}, {NAN, 1.0}}, 0.5), Catch::Contains("finite"));
  CHECK_THROWS_WITH(mission::CoverageGrid({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, 0.0), Catch::Contains("cell size"));
  CHECK_THROWS_WITH(mission::CoverageGrid({{0.0, 0.0}, {1e5, 0.0}, {1e5, 1e5}}, 0.5), Catch::Contains("10 million"));
}
