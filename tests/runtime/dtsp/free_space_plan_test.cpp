// Planning with free space: where no obstacle binds the plans are today's to
// the bit; where obstacles block edges, every edge of the plan has a free
// way and the plan's length counts the detours.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <utility>

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex::dtsp;
using rumex::dubins::Pose;
using rumex::freespace::Circle;
using rumex::freespace::FieldShapes;
using rumex::freespace::FreeSpace;
using rumex::freespace::Polygon;

namespace {

constexpr double kRobotRadius_m = 0.3;

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// Posts of 0.2-0.5 m on the field, none within 0.8 m of a weed's robot disc.
FieldShapes posts_among(const std::vector<Weed>& weeds, int count, double width_m, double height_m,
                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.0, width_m), y(0.0, height_m), r(0.2, 0.5);
  FieldShapes shapes;
  shapes.boundary = rectangle(-3.0, -3.0, width_m + 3.0, height_m + 3.0);
  while (static_cast<int>(shapes.circles.size()) < count) {
    const Circle c{{x(rng), y(rng)}, r(rng)};
    bool clear = true;
    for (const Weed& w : weeds)
      clear &= std::hypot(w.x_m - c.centre.x_m, w.y_m - c.centre.y_m) > c.radius_m + kRobotRadius_m + 0.8;
    if (clear) shapes.circles.push_back(c);
  }
  return shapes;
}

bool same_plans(const Plan& a, const Plan& b) {
  return a.order == b.order && a.headings_rad == b.headings_rad && a.length_m == b.length_m && a.closed == b.closed;
}

// The poses at both ends of the i-th edge of a closed plan.
std::pair<Pose, Pose> edge_poses(const std::vector<Weed>& weeds, const Plan& plan, std::size_t i) {
  const std::size_t n = plan.order.size(), j = (i + 1) % n;
  const Weed& a = weeds[plan.order[i]];
  const Weed& b = weeds[plan.order[j]];
  return {{a.x_m, a.y_m, plan.headings_rad[i]}, {b.x_m, b.y_m, plan.headings_rad[j]}};
}

PlanOptions quick_options(int headings) {
  PlanOptions o;
  o.headings = headings;
  o.rounds = 20;
  o.removal_rounds = 2000;
  o.time_limit_s = 600;  // rounds decide, not the clock
  return o;
}

}  // namespace

TEST_CASE("an edge's length is the plain Dubins length when free and the detour's when blocked, searched once",
          "[dtsp][free space]") {
  const FreeSpaceLengths lengths(FreeSpace(FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}}, {}}, kRobotRadius_m));
  const Pose from{-5.0, 0.0, 0.0}, to{5.0, 0.0, 0.0}, aside{-5.0, 3.0, 0.0};
  CHECK(lengths.length_m(from, aside, 0.5) == rumex::dubins::shortest_path(from, aside, 0.5).length_m());
  CHECK(lengths.detours_searched() == 0);
  const double detour_m = lengths.length_m(from, to, 0.5);
  CHECK(detour_m == lengths.chain(from, to, 0.5).length_m);
  CHECK(detour_m > 10.0);
  CHECK(lengths.detours_searched() == 1);
  CHECK(lengths.length_m(from, to, 0.5) == detour_m);
  CHECK(lengths.detours_searched() == 1);  // kept
  // The same edge driven the other way round is the same curve backwards: no second search.
  const Pose back_from{5.0, 0.0, std::numbers::pi}, back_to{-5.0, 0.0, std::numbers::pi};
  CHECK(lengths.length_m(back_from, back_to, 0.5) == detour_m);
  CHECK(lengths.detours_searched() == 1);
  const auto back = lengths.chain(back_from, back_to, 0.5);
  REQUIRE(back.found());
  CHECK(back.paths.front().start.x_m == back_from.x_m);
  CHECK(std::hypot(back.paths.back().end().x_m - back_to.x_m, back.paths.back().end().y_m - back_to.y_m) < 1e-9);
  for (const auto& path : back.paths) CHECK(lengths.space().is_free(path));
  // Into the post's robot clearance: no way at all.
  CHECK(lengths.length_m(from, Pose{1.1, 0.0, 0.0}, 0.5) == FreeSpaceLengths::kNoWay_m);
  const auto chain = lengths.chain(from, to, 0.5);
  REQUIRE(chain.found());
  for (const auto& path : chain.paths) CHECK(lengths.space().is_free(path));
}

TEST_CASE("where no obstacle binds, plans with free space are the plans without, to the bit", "[dtsp][free space]") {
  const auto weeds = uniform_field(30, 10.0, 10.0, 3);
  // A fence far out and a pond beyond the weeds: no edge the planners ask for comes near either.
  FieldShapes shapes;
  shapes.boundary = rectangle(-40.0, -40.0, 60.0, 60.0);
  shapes.polygons.push_back(rectangle(40.0, 40.0, 45.0, 44.0));
  shapes.circles.push_back(Circle{{-30.0, 20.0}, 2.0});
  auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));
  PlanOptions plain = quick_options(6);
  PlanOptions with_space = plain;
  with_space.free_space = lengths;
  CHECK(same_plans(plan_coupled(weeds, plain), plan_coupled(weeds, with_space)));
  CHECK(same_plans(plan_decoupled(weeds, plain), plan_decoupled(weeds, with_space)));
  PlanOptions open_plain = plain;
  open_plain.open = OpenEnds{Pose{-2.0, -2.0, 0.0}, Pose{12.0, 12.0, 0.0}};
  PlanOptions open_with_space = open_plain;
  open_with_space.free_space = lengths;
  const Plan open_plan = plan_coupled(weeds, open_plain);
  CHECK(same_plans(open_plan, plan_coupled(weeds, open_with_space)));
  const Plan closed_plan = plan_coupled(weeds, plain);
  CHECK(same_plans(refine_headings(weeds, closed_plan, 24, plain.turning_radius_m),
                   refine_headings(weeds, closed_plan, 24, plain.turning_radius_m, std::nullopt, lengths.get())));
  CHECK(same_plans(refine_headings(weeds, open_plan, 24, plain.turning_radius_m, open_plain.open),
                   refine_headings(weeds, open_plan, 24, plain.turning_radius_m, open_plain.open, lengths.get())));
  CHECK(lengths->detours_searched() == 0);
}

TEST_CASE("among posts, every edge of a coupled plan has a free way and the plan's length counts the detours",
          "[dtsp][free space]") {
  const double rho_m = 0.5;
  const auto weeds = uniform_field(24, 8.0, 8.0, 11);
  const FieldShapes shapes = posts_among(weeds, 12, 8.0, 8.0, 5);
  auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));
  PlanOptions o = quick_options(4);
  o.turning_radius_m = rho_m;
  o.free_space = lengths;
  const Plan plan = plan_coupled(weeds, o);
  CHECK(lengths->detours_searched() > 0);  // the posts do block edges the search asked for

  // Independently of the planner's bookkeeping: each edge's plain path or chain, checked exactly.
  double total_m = 0.0;
  std::size_t blocked = 0;
  const std::size_t n = plan.order.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto [from, to] = edge_poses(weeds, plan, i);
    const auto chain = lengths->chain(from, to, rho_m);
    REQUIRE(chain.found());
    blocked += !lengths->space().is_free(rumex::dubins::shortest_path(from, to, rho_m));
    for (const auto& path : chain.paths) CHECK(lengths->space().is_free(path));
    total_m += chain.length_m;
  }
  CHECK(plan.length_m == Approx(total_m).epsilon(1e-12));
  CHECK(plan.length_m < FreeSpaceLengths::kNoWay_m);
  INFO("edges of the plan that needed a detour: " << blocked);

  // The plan without free space is shorter on paper only: driven, its blocked edges cost their detours.
  PlanOptions blind = o;
  blind.free_space = nullptr;
  const Plan unaware = plan_coupled(weeds, blind);
  const double unaware_driven_m = dubins_tour_length(weeds, unaware.order, unaware.headings_rad, rho_m, lengths.get());
  CHECK(unaware.length_m <= unaware_driven_m);
  CHECK(plan.length_m <= unaware_driven_m + 1e-9);
}

// Found on the bundled paddock: the refinement chose fine headings whose
// plain paths cut a tree the coarse plan had gone round, and the drive
// stalled against it.
TEST_CASE("refining the headings through free space keeps every edge free and never lengthens the plan",
          "[dtsp][free space]") {
  const double rho_m = 0.5;
  const auto weeds = uniform_field(24, 8.0, 8.0, 13);
  const FieldShapes shapes = posts_among(weeds, 12, 8.0, 8.0, 8);
  auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));
  PlanOptions o = quick_options(4);
  o.turning_radius_m = rho_m;
  o.free_space = lengths;
  const Plan plan = plan_coupled(weeds, o);
  const std::size_t n = plan.order.size();
  auto blocked_edges = [&](const Plan& p) {
    int blocked = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto [from, to] = edge_poses(weeds, p, i);
      blocked += !lengths->space().is_free(rumex::dubins::shortest_path(from, to, rho_m));
    }
    return blocked;
  };
  // Blind to the posts, the refinement drives through some of them.
  const Plan blind = refine_headings(weeds, plan, 32, rho_m);
  REQUIRE(blocked_edges(blind) > blocked_edges(plan));

  const Plan refined = refine_headings(weeds, plan, 32, rho_m, std::nullopt, lengths.get());
  CHECK(refined.order == plan.order);
  CHECK(refined.length_m <= plan.length_m);
  // Only edges the plan itself went round (with their detours) stay blocked.
  CHECK(blocked_edges(refined) <= blocked_edges(plan));
  double driven_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [from, to] = edge_poses(weeds, refined, i);
    const auto chain = lengths->chain(from, to, rho_m);
    REQUIRE(chain.found());
    driven_m += chain.length_m;
  }
  CHECK(refined.length_m == Approx(driven_m).epsilon(1e-12));
}

TEST_CASE("among obstacles the decoupled baseline re-chooses a heading that leaves an edge no way", "[dtsp][free space]") {
  // A weed 0.5 m below the fence (0.2 m of room for the robot's disc): faced
  // down the field by the Alternating Algorithm, nothing can drive into it.
  const double rho_m = 0.5;
  const std::vector<Weed> weeds{{5.0, 9.5}, {5.0, 5.0}, {8.0, 3.0}, {2.0, 3.0}};
  FieldShapes shapes;
  shapes.boundary = rectangle(0.0, 0.0, 10.0, 10.0);
  auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));
  PlanOptions o = quick_options(8);
  o.turning_radius_m = rho_m;
  const Plan paper = plan_decoupled(weeds, o);
  REQUIRE(dubins_tour_length(weeds, paper.order, paper.headings_rad, rho_m, lengths.get()) >=
          FreeSpaceLengths::kNoWay_m);
  o.free_space = lengths;
  const Plan drivable = plan_decoupled(weeds, o);
  CHECK(drivable.order == paper.order);
  CHECK(drivable.length_m < FreeSpaceLengths::kNoWay_m);
  CHECK(drivable.length_m == dubins_tour_length(weeds, drivable.order, drivable.headings_rad, rho_m, lengths.get()));
  int changed = 0;
  for (std::size_t i = 0; i < weeds.size(); ++i) changed += drivable.headings_rad[i] != paper.headings_rad[i];
  CHECK(changed == 1);  // only the weed under the fence
}

TEST_CASE("the same plan with free space from the same seed, run after run", "[dtsp][free space]") {
  const auto weeds = uniform_field(20, 7.0, 7.0, 21);
  const FieldShapes shapes = posts_among(weeds, 8, 7.0, 7.0, 9);
  PlanOptions o = quick_options(4);
  o.free_space = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));
  const Plan first = plan_coupled(weeds, o);
  o.free_space = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m));  // a cold cache
  CHECK(same_plans(first, plan_coupled(weeds, o)));
}
