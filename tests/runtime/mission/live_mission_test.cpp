// The live mission: weeds found on the way are driven to and treated, weeds
// found absent are never stopped on, and each weed is visited once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/mission/live_drive.hpp"
#include "rumex/mission/live_mission.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

// Controllers in tests solve to convergence: no wall-time budget decides.
nmpc::NmpcSettings untimed() {
  nmpc::NmpcSettings s;
  s.time_budget_s = 0.0;
  return s;
}

// Three weeds ahead of a robot at the origin facing them, in that order.
const std::vector<dtsp::Weed> kRow{{2.0, 0.0}, {4.0, 0.5}, {6.0, 0.0}};
const dtsp::Plan kRowPlan{{0, 1, 2}, {0.0, 0.0, 0.0}, 0.0, false};

// Ten weeds in two rows 3 m apart, planned in a zigzag that crosses the
// field each time, for a robot at (-1, 0) facing them.
std::vector<dtsp::Weed> two_rows() {
  std::vector<dtsp::Weed> weeds;
  for (int i = 0; i < 5; ++i) weeds.push_back({1.5 * i, 0.0}), weeds.push_back({1.5 * i, 3.0});
  return weeds;
}
const dtsp::Plan kZigzag{{0, 9, 2, 7, 4, 5, 6, 3, 8, 1}, std::vector<double>(10, 0.0), 0.0, false};

// The robot's loop on `live` from (-1, 0) facing the rows, without noise,
// until the tour is done (at most 6000 samples).
void drive_to_the_end(nmpc::NmpcController& controller, mission::LiveMission& live) {
  std::vector<double> state(controller.layout().nx, 0.0);
  state[0] = -1.0;
  const double dt = controller.layout().dt_s;
  for (int k = 0; k < 6000 && !live.done(); ++k) {
    const nmpc::DriverOutput out = live.update(state, k * dt);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
  }
}

// A background search ended by its rounds, waited for at each weed: the
// same run every time.
mission::LiveMissionSettings improving_settings() {
  mission::LiveMissionSettings settings;
  dtsp::PlanOptions search;
  search.rounds = 20;
  search.time_limit_s = 1e6;
  settings.improve = search;
  settings.wait_for_improvement = true;
  return settings;
}

}  // namespace

TEST_CASE("a robot loop on a live mission: a weed dropped while driven to is skipped, one added is treated",
          "[mission][live][closed-loop]") {
  const std::vector<dtsp::Weed>& weeds = kRow;
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, weeds, kRowPlan, {0.0, 0.0, 0.0}, {});
  std::vector<double> state(controller.layout().nx, 0.0);
  const double dt = controller.layout().dt_s;
  int added = -1;
  for (int k = 0; k < 3000 && !live.done(); ++k) {
    const double t = k * dt;
    if (k == 10) live.remove_weed(0, t);  // driving to it: not there after all
    if (k == 40) added = live.add_weed({5.0, 2.0}, t);
    const nmpc::DriverOutput out = live.update(state, t);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
  }
  REQUIRE(live.done());
  CHECK(controller.failed_solves() == 0);
  const std::vector<int>& ids = live.visit_ids();
  CHECK(std::count(ids.begin(), ids.end(), 0) == 0);
  CHECK(std::set<int>(ids.begin(), ids.end()) == std::set<int>{1, 2, added});
  CHECK(ids.size() == 3);
  const std::map<int, dtsp::Weed> where{{1, weeds[1]}, {2, weeds[2]}, {added, {5.0, 2.0}}};
  for (std::size_t k = 0; k < live.visits().size(); ++k) {
    const dubins::Pose weed = live.visited_weed(k);
    CHECK(std::hypot(weed.x_m - where.at(ids[k]).x_m, weed.y_m - where.at(ids[k]).y_m) < 1e-9);
    CHECK_FALSE(live.visits()[k].missed);
    CHECK(live.visits()[k].final_error_m <= 0.05);
  }
  // The log: the drop, the addition and three treatments, in time order.
  const auto& log = live.log();
  REQUIRE(log.size() == 5);
  CHECK(log[0].kind == mission::LiveEventKind::kDropped);
  CHECK(log[0].weed_id == 0);
  CHECK(log[1].kind == mission::LiveEventKind::kAdded);
  CHECK(std::is_sorted(log.begin(), log.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; }));
}

TEST_CASE("a field known in part: every weed that comes into view is treated, no false one is stopped on",
          "[mission][live][closed-loop]") {
  mission::Field field;
  field.weeds = dtsp::uniform_field(14, 8.0, 8.0, 4);
  mission::Discovery discovery;
  discovery.known_fraction = 0.5;
  discovery.false_detections = 0.3;
  discovery.sensor_range_m = 3.0;
  discovery.seed = 2;
  mission::PlanSettings plan;
  plan.planner.turning_radius_m = 0.55;
  plan.planner.rounds = 20;
  plan.planner.time_limit_s = 1e6;  // ended by its rounds
  plan.refine_headings = 0;
  mission::DriveSettings drive;
  drive.nmpc = untimed();
  drive.start = dubins::Pose{-1.0, -1.0, 0.0};
  const mission::LiveDrive live = mission::drive_live(unicycle_nlp, field, discovery, plan, drive);

  REQUIRE(live.map.hidden.size() == 7);
  const auto false_on_map = std::count(live.map.true_index.begin(), live.map.true_index.end(), -1);
  CHECK(false_on_map == 4);
  const auto count = [&](mission::LiveEventKind kind) {
    return std::count_if(live.log.begin(), live.log.end(), [&](const auto& e) { return e.kind == kind; });
  };
  CHECK(count(mission::LiveEventKind::kAdded) == 7 - live.never_seen);
  CHECK(count(mission::LiveEventKind::kAdded) > 0);
  CHECK(count(mission::LiveEventKind::kDropped) == false_on_map);  // each found absent before the robot got there
  CHECK(live.false_visited == 0);
  CHECK(live.true_treated == 14 - live.never_seen);
  CHECK(live.result.solver_failures == 0);
  std::vector<int> visited = live.visited_true;
  std::sort(visited.begin(), visited.end());
  CHECK(std::adjacent_find(visited.begin(), visited.end()) == visited.end());  // none twice
}

TEST_CASE("a live mission refuses what it cannot drive", "[mission][live]") {
  const std::vector<dtsp::Weed> weeds{{2.0, 0.0}, {4.0, 0.5}};
  const dtsp::Plan plan{{0, 1}, {0.0, 0.0}, 0.0, false};
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMissionSettings with_end;
  with_end.tour.end = dubins::Pose{0.0, 0.0, 0.0};
  CHECK_THROWS_WITH(mission::LiveMission(controller, weeds, plan, {0.0, 0.0, 0.0}, with_end),
                    Catch::Contains("no end pose"));
  mission::LiveMissionSettings never = improving_settings();
  never.improve_every = 0;
  CHECK_THROWS_WITH(mission::LiveMission(controller, weeds, plan, {0.0, 0.0, 0.0}, never),
                    Catch::Contains("improve_every must be >= 1"));
  mission::LiveMission live(controller, weeds, plan, {0.0, 0.0, 0.0}, {});
  CHECK_THROWS_WITH(live.remove_weed(7, 0.0), Catch::Contains("no weed with id 7"));
  CHECK_THROWS_WITH(live.add_weed({NAN, 1.0}, 0.0), Catch::Contains("finite"));
  mission::Field field;
  field.weeds = weeds;
  mission::Discovery bad;
  bad.known_fraction = 0.0;
  CHECK_THROWS_WITH(mission::weed_map(field, bad, 0.3), Catch::Contains("known fraction"));
  bad.known_fraction = 1.0;
  bad.sensor_range_m = -1.0;
  CHECK_THROWS_WITH(mission::weed_map(field, bad, 0.3), Catch::Contains("sensor range"));
  bad.sensor_range_m = 3.0;
  bad.false_detections = NAN;
  CHECK_THROWS_WITH(mission::weed_map(field, bad, 0.3), Catch::Contains("false detections"));
  mission::Field empty;
  CHECK_THROWS_WITH(mission::weed_map(empty, {}, 0.3), Catch::Contains("no weeds"));
}

TEST_CASE("the background search's shorter plan of the rest is taken at a weed, the same on every run",
          "[mission][live][closed-loop]") {
  const std::vector<dtsp::Weed> weeds = two_rows();
  const dtsp::Plan& zigzag = kZigzag;
  const mission::LiveMissionSettings settings = improving_settings();
  auto drive = [&] {
    nmpc::NmpcController controller(unicycle_nlp, untimed());
    mission::LiveMission live(controller, weeds, zigzag, {-1.0, 0.0, 0.0}, settings);
    drive_to_the_end(controller, live);
    REQUIRE(live.done());
    CHECK(controller.failed_solves() == 0);
    return std::make_pair(live.visit_ids(), live.log());
  };
  const auto [ids, log] = drive();
  CHECK(std::set<int>(ids.begin(), ids.end()).size() == 10);  // each weed once
  CHECK(ids.size() == 10);
  const auto improved = std::count_if(log.begin(), log.end(),
                                      [](const auto& e) { return e.kind == mission::LiveEventKind::kImproved; });
  CHECK(improved >= 1);
  for (const auto& e : log)
    if (e.kind == mission::LiveEventKind::kImproved) CHECK(e.length_after_m < e.length_before_m);
  // The zigzag's order is not what was driven.
  CHECK(ids != std::vector<int>(zigzag.order.begin(), zigzag.order.end()));
  // Seeded and waited for: the same visits on a second run.
  CHECK(drive().first == ids);
}

TEST_CASE("improve_every: a background search starts at every so many arrivals only", "[mission][live][closed-loop]") {
  // The zigzag's ten weeds: a search starts at each arrival while four
  // stops or more are left, or at every other one of those, or at the first.
  auto searches = [](int every) {
    mission::LiveMissionSettings settings = improving_settings();
    settings.improve_every = every;
    nmpc::NmpcController controller(unicycle_nlp, untimed());
    mission::LiveMission live(controller, two_rows(), kZigzag, {-1.0, 0.0, 0.0}, settings);
    drive_to_the_end(controller, live);
    REQUIRE(live.done());
    CHECK(live.visit_ids().size() == 10);
    CHECK_FALSE(live.search_under_way());  // the last was taken at its arrival
    return live.searches_started();
  };
  const int at_each = searches(1);
  CHECK(at_each >= 5);
  CHECK(searches(2) == (at_each + 1) / 2);
  CHECK(searches(1000) == 1);
}

TEST_CASE("search_under_way: from the arrival that starts a search until its plan is done",
          "[mission][live][closed-loop]") {
  // A search the loop holds at its pause points (the mission's own pause
  // off, so that it keeps the caller's) and does not wait for: under way on
  // every sample after the first arrival, however fast the machine.
  auto held = std::make_shared<std::atomic<bool>>(true);
  mission::LiveMissionSettings settings = improving_settings();
  settings.wait_for_improvement = false;
  settings.pause_improvement_while_solving = false;
  settings.improve->pause_point = [held] { held->wait(true); };
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, two_rows(), kZigzag, {-1.0, 0.0, 0.0}, settings);
  std::vector<double> state(controller.layout().nx, 0.0);
  state[0] = -1.0;
  const double dt = controller.layout().dt_s;
  int before = 0, after = 0;
  for (int k = 0; k < 6000 && after < 50; ++k) {
    const nmpc::DriverOutput out = live.update(state, k * dt);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
    if (live.searches_started() == 0) {
      ++before;
      CHECK_FALSE(live.search_under_way());
    } else {
      ++after;
      CHECK(live.search_under_way());
    }
  }
  CHECK(before > 0);
  CHECK(after == 50);
  held->store(false);
  held->notify_all();  // the mission, destroyed, waits for the search to end
}

TEST_CASE("a shorter plan of the rest is taken though weeds were found while it was searched",
          "[mission][live][closed-loop]") {
  // The zigzag again, and a weed found on every leg: each search plans a
  // tour that has changed by the time it is ready. Its plan is taken with
  // the new weeds put in, so the drive still leaves the zigzag.
  const std::vector<dtsp::Weed> weeds = two_rows();
  const std::vector<dtsp::Weed> found{{0.75, 3.0}, {2.25, 0.0}, {3.75, 3.0}, {5.25, 0.0},
                                      {0.75, 0.0}, {2.25, 3.0}, {3.75, 0.0}, {5.25, 3.0}};
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, weeds, kZigzag, {-1.0, 0.0, 0.0}, improving_settings());
  std::vector<double> state(controller.layout().nx, 0.0);
  state[0] = -1.0;
  const double dt = controller.layout().dt_s;
  std::size_t treated_seen = 0, next_found = 0;
  int add_at = -1;
  for (int k = 0; k < 8000 && !live.done(); ++k) {
    const auto treated = static_cast<std::size_t>(std::count_if(
        live.log().begin(), live.log().end(), [](const auto& e) { return e.kind == mission::LiveEventKind::kTreated; }));
    if (treated > treated_seen) treated_seen = treated, add_at = k + 5;  // a few samples into the next leg
    if (k == add_at && next_found < found.size()) live.add_weed(found[next_found++], k * dt);
    const nmpc::DriverOutput out = live.update(state, k * dt);
    state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
  }
  REQUIRE(live.done());
  CHECK(controller.failed_solves() == 0);
  CHECK(next_found == found.size());
  const std::vector<int>& ids = live.visit_ids();
  CHECK(ids.size() == weeds.size() + found.size());  // every weed once, the found ones too
  CHECK(std::set<int>(ids.begin(), ids.end()).size() == ids.size());
  const auto& log = live.log();
  const auto improved =
      std::count_if(log.begin(), log.end(), [](const auto& e) { return e.kind == mission::LiveEventKind::kImproved; });
  CHECK(improved >= 1);
  for (const auto& e : log)
    if (e.kind == mission::LiveEventKind::kImproved) CHECK(e.length_after_m < e.length_before_m);
}

TEST_CASE("the follower's tour can be changed only after the segment it drives", "[mission][live]") {
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  const dubins::Path first = dubins::shortest_path({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 0.55);
  const dubins::Path second = dubins::shortest_path({2.0, 0.0, 0.0}, {4.0, 1.0, 0.0}, 0.55);
  nmpc::TourFollower follower(controller, {first, second});
  CHECK_THROWS_WITH(follower.replace_after(-1, {second}, {true}), Catch::Contains("after the current one"));
  CHECK_THROWS_WITH(follower.replace_after(0, {second}, {}), Catch::Contains("one ends-on-weed flag per segment"));
  CHECK_THROWS_WITH(follower.skip_to(0), Catch::Contains("after the current one"));
  CHECK_THROWS_WITH(follower.skip_to(2), Catch::Contains("after the current one"));
  follower.replace_after(0, {second, second}, {false, true});
  CHECK(follower.segments() == 3);
}

TEST_CASE("a live mission drops the stop after the one driven to, and starts again for a weed found after the last",
          "[mission][live][closed-loop]") {
  const std::vector<dtsp::Weed>& weeds = kRow;
  nmpc::NmpcController controller(unicycle_nlp, untimed());
  mission::LiveMission live(controller, weeds, kRowPlan, {0.0, 0.0, 0.0}, {});
  std::vector<double> state(controller.layout().nx, 0.0);
  const double dt = controller.layout().dt_s;
  int k = 0;
  auto drive_until_done = [&] {
    for (const int last = k + 3000; k < last && !live.done(); ++k) {
      if (k == 5) live.remove_weed(1, k * dt);  // the next stop, not the one driven to
      const nmpc::DriverOutput out = live.update(state, k * dt);
      state = sim::integrate(unicycle_nlp, state, out.step.input, dt, 10);
    }
  };
  drive_until_done();
  REQUIRE(live.done());
  CHECK(live.visit_ids() == std::vector<int>{0, 2});
  // Standing on the last weed, the camera finds one more: the mission starts again from there.
  const int late = live.add_weed({7.0, 2.5}, k * dt);
  CHECK_FALSE(live.done());
  drive_until_done();
  REQUIRE(live.done());
  CHECK(live.visit_ids() == std::vector<int>{0, 2, late});
  CHECK(std::hypot(live.visited_weed(2).x_m - 7.0, live.visited_weed(2).y_m - 2.5) < 1e-12);
  CHECK(live.visits().back().final_error_m <= 0.05);
  CHECK(controller.failed_solves() == 0);
}
