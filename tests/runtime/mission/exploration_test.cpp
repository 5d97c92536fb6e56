// The exploration leg: after the tour, the robot drives to look at what its
// camera never saw, and a weed it finds there is treated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numbers>

#include "rumex/mission/exploration.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

nmpc::NmpcSettings untimed() {
  nmpc::NmpcSettings s;
  s.time_budget_s = 0.0;  // solved to convergence: no wall-time budget decides
  return s;
}

// Three weeds in a row ahead of a robot at the origin, and a fourth the map
// lacks, 3.8 m beside the row: farther than the camera's 3 m from anywhere
// the tour goes.
const std::vector<dtsp::Weed> kRow{{2.0, 0.0}, {4.0, 0.5}, {6.0, 0.0}};
const dtsp::Plan kRowPlan{{0, 1, 2}, {0.0, 0.0, 0.0}, 0.0, false};
const dtsp::Weed kHidden{3.0, 3.8};
const std::vector<mission::Point> kField{{-0.5, -1.5}, {7.0, -1.5}, {7.0, 4.5}, {-0.5, 4.5}};
const mission::Camera kCamera{3.0, 2.0 * std::numbers::pi / 3.0};

struct Outcome {
  int hidden_id = -1;
  std::size_t visits_when_seen = 0;
  std::vector<int> visit_ids;
  double explored_m = 0.0;
  int legs = 0;
  int unseen = 0;
  int failed_solves = 0;
};

// The robot's loop with a camera that finds kHidden once it is in view.
Outcome drive(double budget_m, const mission::Camera& camera = kCamera,
              int max_failed_legs = mission::ExplorationSettings{}.max_failed_legs) {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, kRow, kRowPlan, {0.0, 0.0, 0.0}, {});
  mission::ExplorationSettings settings;
  settings.budget_m = budget_m;
  settings.follower.turning_radius_m = 0.55;
  settings.max_failed_legs = max_failed_legs;
  mission::Exploration explore(live, controller, mission::CoverageGrid(kField, 0.5), camera, settings);
  std::vector<double> state(controller.layout().nx, 0.0);
  const double dt = controller.layout().dt_s;
  Outcome o;
  for (int k = 0; k < 20000 && !explore.done(); ++k) {
    const dubins::Pose pose{state[0], state[1], state[2]};
    if (o.hidden_id < 0 && mission::in_view(camera, pose, {kHidden.x_m, kHidden.y_m})) {
      o.hidden_id = live.add_weed(kHidden, k * dt);
      o.visits_when_seen = live.visits().size();
    }
    const nmpc::DriverOutput out = explore.update(state, k * dt);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
  }
  REQUIRE(explore.done());
  o.visit_ids = live.visit_ids();
  o.explored_m = explore.explored_m();
  o.legs = explore.legs();
  o.unseen = explore.coverage().unseen();
  o.failed_solves = controller.failed_solves();
  return o;
}

}  // namespace

TEST_CASE("an exploration leg finds a weed the tour never came near, and the mission treats it",
          "[mission][live][exploration][closed-loop]") {
  const Outcome o = drive(INFINITY);
  REQUIRE(o.hidden_id >= 0);
  CHECK(o.visits_when_seen == kRow.size());  // seen only once the tour was done: on the exploration
  CHECK(o.visit_ids.size() == kRow.size() + 1);  // every weed once, the found one too
  CHECK(std::count(o.visit_ids.begin(), o.visit_ids.end(), o.hidden_id) == 1);
  CHECK(o.unseen == 0);  // every cell the robot can stand on has been in view
  CHECK(o.legs >= 1);
  CHECK(o.explored_m > 0.0);
  CHECK(o.failed_solves == 0);
}

TEST_CASE("an exploration with no budget ends with the tour, and the weed beside it stays unseen",
          "[mission][live][exploration][closed-loop]") {
  const Outcome o = drive(0.0);
  CHECK(o.hidden_id < 0);
  CHECK(o.visit_ids.size() == kRow.size());
  CHECK(o.unseen > 0);
  CHECK(o.explored_m == 0.0);
}

TEST_CASE("an exploration's budget ends a leg in progress", "[mission][live][exploration][closed-loop]") {
  // 1 m: ended in the middle of a leg; the robot drives 5 cm a sample at most.
  const Outcome o = drive(1.0);
  CHECK(o.explored_m >= 1.0);
  CHECK(o.explored_m <= 1.0 + 0.06);
  CHECK(o.legs >= 1);
  CHECK(o.visit_ids.size() == kRow.size());
}

TEST_CASE("an exploration whose legs never bring their cell into view gives up after so many in a row",
          "[mission][live][exploration][closed-loop]") {
  // A camera that sees nothing (no range): every leg ends with its cell
  // unseen, and the robot must stop rather than drive on for ever.
  mission::Camera blind = kCamera;
  blind.range_m = 0.0;
  const Outcome o = drive(INFINITY, blind, 3);
  CHECK(o.legs == 3);
  CHECK(o.unseen > 0);
  CHECK(o.visit_ids.size() == kRow.size());  // the tour itself is driven as ever
  CHECK(o.explored_m > 0.0);
  CHECK(o.failed_solves == 0);
}

TEST_CASE("an exploration from a robot that stopped facing the fence drives no leg into it",
          "[mission][live][exploration][closed-loop]") {
  // The tour's one weed 0.4 m from the east fence, reached facing it: a
  // forward-only robot at a 0.55 m radius cannot turn away inside the
  // fence, so every leg would leave it (the controller here has no fence
  // rows to hold it). No leg has a way through free space: each counts as
  // failed, none is driven, and the exploration ends where the robot stands.
  const std::vector<dtsp::Weed> by_the_fence{{6.6, 0.0}};
  const dtsp::Plan plan{{0}, {0.0}, 0.0, false};
  freespace::FieldShapes fence;
  fence.boundary = freespace::Polygon{};
  for (const mission::Point& p : kField) fence.boundary->corners.push_back({p.x_m, p.y_m});
  constexpr double kRobotRadius_m = 0.3;
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, by_the_fence, plan, {0.0, 0.0, 0.0}, {});
  mission::ExplorationSettings settings;
  settings.follower.turning_radius_m = 0.55;
  settings.free_space =
      std::make_shared<const dtsp::FreeSpaceLengths>(freespace::FreeSpace(fence, kRobotRadius_m));
  mission::Exploration explore(live, controller, mission::CoverageGrid(kField, 0.5), kCamera, settings);
  std::vector<double> state(controller.layout().nx, 0.0);
  const double dt = controller.layout().dt_s;
  double easternmost_m = 0.0;
  for (int k = 0; k < 20000 && !explore.done(); ++k) {
    const nmpc::DriverOutput out = explore.update(state, k * dt);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
    easternmost_m = std::max(easternmost_m, state[0]);
  }
  REQUIRE(explore.done());
  CHECK(live.visit_ids().size() == 1);
  CHECK(explore.legs() == 0);
  CHECK(explore.explored_m() == 0.0);
  CHECK(explore.coverage().unseen() > 0);
  CHECK(easternmost_m <= 7.0 - kRobotRadius_m);  // the disc stayed inside the fence
}

TEST_CASE("an exploration refuses a budget below zero", "[mission][exploration][errors]") {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, kRow, kRowPlan, {0.0, 0.0, 0.0}, {});
  mission::ExplorationSettings settings;
  settings.budget_m = -1.0;
  CHECK_THROWS_WITH(mission::Exploration(live, controller, mission::CoverageGrid(kField, 0.5), kCamera, settings),
                    Catch::Contains("budget"));
}

TEST_CASE("an exploration refuses to give up after fewer than one failed leg", "[mission][exploration][errors]") {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, kRow, kRowPlan, {0.0, 0.0, 0.0}, {});
  mission::ExplorationSettings settings;
  settings.max_failed_legs = 0;
  CHECK_THROWS_WITH(mission::Exploration(live, controller, mission::CoverageGrid(kField, 0.5), kCamera, settings),
                    Catch::Contains("max_failed_legs must be >= 1"));
}
