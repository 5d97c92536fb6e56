// The mission layer's planning: where a baseline's closed tour is entered
// from the robot's pose.
#include <catch2/catch.hpp>

#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/mission/plan.hpp"

using namespace rumex;

TEST_CASE("an open plan of a baseline starts at the stop the drive would enter the closed tour at",
          "[mission][open]") {
  mission::Field field;
  field.weeds = dtsp::uniform_field(20, 10.0, 10.0, 4);
  mission::PlanSettings settings;
  // Just beside weed 0, facing away from it: the nearest weed is not the
  // nearest stop by Dubins length, so the two rules would disagree here.
  const dtsp::Weed& w0 = field.weeds[0];
  settings.planner.open = dtsp::OpenEnds{{w0.x_m - 0.3, w0.y_m, 3.14159}, std::nullopt};
  for (const mission::Method method : {mission::Method::kDecoupled, mission::Method::kEuclidean}) {
    const mission::PlannedTour closed = mission::plan_field(field, method, mission::PlanSettings{}, 0.3);
    const mission::PlannedTour open = mission::plan_field(field, method, settings, 0.3);
    const std::size_t entry =
        mission::entry_stop(closed.tour.stops, settings.planner.open->start, settings.planner.turning_radius_m);
    INFO(mission::to_string(method));
    REQUIRE(open.tour.start);
    CHECK(open.tour.order.front() == closed.tour.order[entry]);
    CHECK(open.tour.stops.front().heading_rad == closed.tour.stops[entry].heading_rad);
    CHECK(open.tour.order.size() == field.weeds.size());
  }
}
