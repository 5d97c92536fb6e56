// Which weeds a forward-only robot cannot reach and leave again: a field
// built by hand with one weed of each kind, and the indices found.
#include <catch2/catch.hpp>

#include <cmath>

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/mission/reachability.hpp"

using namespace rumex;

namespace {

constexpr double kTurningRadius_m = 0.55, kRobotRadius_m = 0.3;  // the cli's defaults
constexpr int kHeadings = 10;

// A 20 m square fence with a 1 m wide, 3 m deep notch on the east side (the
// robot disc and the plan's margin, 0.8 m, fit in it; turning round takes
// 2 rho + 0.8 = 1.9 m) and a 3 m wide, 3 m deep pocket on the west side.
mission::Field hand_built_field() {
  mission::Field field;
  field.boundary = {{0, 0},  {20, 0},  {20, 9.5}, {23, 9.5}, {23, 10.5}, {20, 10.5},
                    {20, 20}, {0, 20}, {0, 7},    {-3, 7},   {-3, 4},    {0, 4}};
  field.weeds = {{5, 5}, {10, 10}, {15, 5}, {15, 15},
                 {22.4, 10},   // 4: at the end of the notch
                 {5, 15},      // 5: inside a ring of posts
                 {-2, 5.5},    // 6: at the end of the wide pocket: room to turn
                 {10, 16}};    // 7: 0.35 m from a stake: the robot fits, not with the plan's margin
  // Ten posts of 0.35 m 2.2 m around weed 5: gaps of 0.66 m between them,
  // narrower than the robot with the margin; room inside to turn.
  for (int k = 0; k < 10; ++k) {
    const double angle = k * 6.283185307179586 / 10;
    field.obstacles.push_back({"post " + std::to_string(k), {5 + 2.2 * std::cos(angle), 15 + 2.2 * std::sin(angle)}, 0.35, {}});
  }
  field.obstacles.push_back({"stake", {10.55, 16}, 0.2, {}});
  return field;
}

}  // namespace

TEST_CASE("a weed at the end of a narrow notch, one in a ring of posts and one without room are unreachable",
          "[mission][reachability]") {
  const std::vector<mission::UnreachableWeed> found = mission::unreachable_weeds(
      hand_built_field(), kTurningRadius_m, kRobotRadius_m, kHeadings, dtsp::FreeSpaceLengths::planning_limits());
  std::vector<int> weeds;
  for (const auto& u : found) weeds.push_back(u.weed);
  CHECK(weeds == std::vector<int>{4, 5, 7});
  REQUIRE(found.size() == 3);
  CHECK(found[0].why == mission::Unreachable::kNoPath);  // the notch: every way in ends facing its end
  CHECK(found[1].why == mission::Unreachable::kNoPath);  // walled in: the search ends, proved
  CHECK(found[2].why == mission::Unreachable::kNoRoom);
}

TEST_CASE("a ring of posts with a gap wide enough to drive through keeps its weed reachable", "[mission][reachability]") {
  mission::Field field = hand_built_field();
  field.obstacles.erase(field.obstacles.begin());  // post 0, east of weed 5: a gap of 1.9 m
  const auto found = mission::unreachable_weeds(field, kTurningRadius_m, kRobotRadius_m, kHeadings,
                                                dtsp::FreeSpaceLengths::planning_limits());
  std::vector<int> weeds;
  for (const auto& u : found) weeds.push_back(u.weed);
  CHECK(weeds == std::vector<int>{4, 7});
}

TEST_CASE("a field without fence or obstacles has every weed reachable", "[mission][reachability]") {
  mission::Field open;
  open.weeds = {{0, 0}, {0.1, 0}, {5, 5}};
  CHECK(mission::unreachable_weeds(open, kTurningRadius_m, kRobotRadius_m, kHeadings, {}).empty());
}

TEST_CASE("a search that spends its limit is told apart from a proof", "[mission][reachability]") {
  detour::SearchLimits tiny = dtsp::FreeSpaceLengths::planning_limits();
  tiny.max_expansions = 20;  // the notch's searches give up long before the lattice is exhausted
  const auto found = mission::unreachable_weeds(hand_built_field(), kTurningRadius_m, kRobotRadius_m, kHeadings, tiny);
  REQUIRE(!found.empty());
  CHECK(found.front().weed == 4);
  CHECK(found.front().why == mission::Unreachable::kSearchGaveUp);
}
