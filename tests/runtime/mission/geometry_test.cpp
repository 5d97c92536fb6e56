// The plan's checks against the field: exact, so that a breach between two
// samples is found, and a polygon is judged by its outline, not its circle.
#include <catch2/catch.hpp>

#include "rumex/mission/geometry.hpp"

using namespace rumex;

namespace {

dubins::Path straight(double x0, double y0, double x1, double y1) {
  const double heading = std::atan2(y1 - y0, x1 - x0);
  return dubins::shortest_path({x0, y0, heading}, {x1, y1, heading}, 1.0);
}

}  // namespace

TEST_CASE("a corner of a polygon obstacle grazed between two 5 cm samples is a crossing") {
  // A triangle whose tip pokes 2 mm above a straight path at y = 0: the path
  // crosses it for half a millimetre around x = 1.025, between the samples
  // at 1.00 and 1.05.
  mission::Obstacle tip = mission::obstacle_around("spike", {{1.025, 0.002}, {0.9, -1.0}, {1.15, -1.0}});
  const auto crossings = mission::stretches_within({straight(0, 0, 2, 0)}, tip, 0.0);
  REQUIRE(crossings.size() == 1);
  CHECK(crossings[0].from_m == Approx(1.025).margin(0.003));
  CHECK(crossings[0].to_m - crossings[0].from_m < 0.01);
}

TEST_CASE("beside a long thin polygon, outside its outline but inside the circle around it, is no crossing") {
  mission::Obstacle trough = mission::obstacle_around("trough", {{0, 0}, {4, 0}, {4, 0.5}, {0, 0.5}});
  REQUIRE(trough.radius_m > 2.0);  // the circle around it reaches 1.8 m above the trough
  CHECK(mission::stretches_within({straight(-1, 1.0, 5, 1.0)}, trough, 0.3).empty());
  CHECK(mission::stretches_within({straight(-1, 0.7, 5, 0.7)}, trough, 0.3).size() == 1);  // 0.2 m above: too close
}

TEST_CASE("the fence is crossed where the robot's disc reaches over it, not only where its centre does") {
  const std::vector<mission::Point> fence{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const auto path = straight(1, 0.2, 9, 0.2);  // the centre inside, 0.2 m from the fence
  CHECK(mission::stretches_outside({path}, fence).empty());
  const auto crossed = mission::stretches_outside({path}, fence, 0.3);
  REQUIRE(crossed.size() == 1);
  CHECK(crossed[0].from_m == Approx(0.0).margin(1e-9));
  CHECK(crossed[0].to_m == Approx(path.length_m()).margin(1e-9));
}
