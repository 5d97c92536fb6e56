// The live tour: weeds found on the way are inserted at their cheapest place
// and heading, every weed stays in it exactly once until it is done or
// dropped, and the stop being driven to is never touched.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>

#include "rumex/dtsp/live_tour.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex::dtsp;
using rumex::dubins::Pose;

namespace {

Plan coupled_plan(const std::vector<Weed>& weeds) {
  PlanOptions o;
  o.turning_radius_m = 0.55;
  o.rounds = 20;
  o.time_limit_s = 1e6;  // ended by its rounds: the same plan on any machine
  return plan_coupled(weeds, o);
}

std::multiset<int> ids_of(const LiveTour& live) {
  std::multiset<int> ids;
  for (const LiveStop& s : live.stops()) ids.insert(s.id);
  return ids;
}

// The least any place after the first stop, at any of K headings, adds to
// the path: every place tried, by plain Dubins lengths.
double cheapest_insertion_m(const LiveTour& live, const Weed& w) {
  const auto& stops = live.stops();
  const double rho = live.options().turning_radius_m;
  const int k = live.options().headings;
  auto d = [&](const Pose& a, const Pose& b) { return rumex::dubins::shortest_path(a, b, rho).length_m(); };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < stops.size(); ++p)
    for (int h = 0; h < k; ++h) {
      const Pose at{w.x_m, w.y_m, 2.0 * std::numbers::pi * h / k};
      const double added = p + 1 < stops.size()
                               ? d(stops[p].pose(), at) + d(at, stops[p + 1].pose()) - d(stops[p].pose(), stops[p + 1].pose())
                               : d(stops[p].pose(), at);
      best = std::min(best, added);
    }
  return best;
}

}  // namespace

TEST_CASE("a weed found on the way goes where it adds least, at its best heading, after the stop driven to",
          "[dtsp][live]") {
  const std::vector<Weed> weeds = uniform_field(40, 12.0, 12.0, 7);
  LiveTourOptions options;
  options.places = 1000;     // every place: the brute force below tries them all
  options.repair_reach = 0;  // the insertion alone
  LiveTour live(weeds, coupled_plan(weeds), options);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(0.0, 12.0);
  for (int i = 0; i < 30; ++i) {
    const Weed w{coordinate(rng), coordinate(rng)};
    const LiveStop front = live.stops().front();
    const double before = live.length_m();
    const double expected = cheapest_insertion_m(live, w);
    const int id = live.add_weed(w);
    CHECK(live.length_m() == Approx(before + expected).epsilon(1e-12).margin(1e-9));
    CHECK(live.contains(id));
    CHECK(live.stops().front().id == front.id);
    CHECK(live.stops().front().heading_rad == front.heading_rad);
  }
}

TEST_CASE("the heading repair after an insertion never lengthens the path, and the nearest places find the cheapest",
          "[dtsp][live]") {
  const std::vector<Weed> weeds = clustered_field(60, 10.0, 10.0, 3);
  const Plan plan = coupled_plan(weeds);
  LiveTourOptions all_places;
  all_places.places = 1000;
  all_places.repair_reach = 0;
  LiveTourOptions defaults;  // 24 nearest stops' places, repair 2 either side
  LiveTour brute(weeds, plan, all_places), live(weeds, plan, defaults);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0);
  for (int i = 0; i < 40; ++i) {
    const Weed w{coordinate(rng), coordinate(rng)};
    const double cheapest = cheapest_insertion_m(live, w);
    const double before = live.length_m();
    live.add_weed(w);
    CHECK(live.length_m() <= before + cheapest + 1e-9);
    brute.add_weed(w);
  }
  // Both tours hold the same weeds; the repaired one is no longer.
  CHECK(ids_of(live) == ids_of(brute));
  CHECK(live.length_m() <= brute.length_m() + 1e-9);
}

TEST_CASE("every weed stays in the live tour exactly once, through additions, drops and treatments",
          "[dtsp][live]") {
  const std::vector<Weed> weeds = uniform_field(25, 8.0, 8.0, 2);
  LiveTourOptions options;
  options.end = Pose{-1.0, -1.0, 0.0};  // a gate after the last weed
  LiveTour live(weeds, coupled_plan(weeds), options);
  std::set<int> expected;
  for (int i = 0; i < 25; ++i) expected.insert(i);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(0.0, 8.0);
  std::set<int> done;
  std::vector<Weed> treated_at;
  for (int step = 0; step < 200 && !live.empty(); ++step) {
    switch (rng() % 3) {
      case 0: expected.insert(live.add_weed({coordinate(rng), coordinate(rng)})); break;
      case 1: {  // a weed somewhere in the tour is not there
        const int id = live.stops()[rng() % live.stops().size()].id;
        live.remove_weed(id);
        expected.erase(id);
        break;
      }
      default: {  // the robot treats the stop it drove to
        const LiveStop front = live.stops().front();
        live.weed_done(front.id);
        expected.erase(front.id);
        done.insert(front.id);
        treated_at.push_back(front.weed);
      }
    }
    const std::multiset<int> ids = ids_of(live);
    REQUIRE(std::set<int>(ids.begin(), ids.end()).size() == ids.size());  // none twice
    REQUIRE(std::set<int>(ids.begin(), ids.end()) == expected);          // none lost
    for (int id : done) REQUIRE_FALSE(live.contains(id));                // none visited again
  }
  // Into an emptied tour a weed becomes its only stop.
  while (!live.empty()) live.weed_done(live.stops().front().id);
  const int last = live.add_weed({2.0, 2.0});
  REQUIRE(live.stops().size() == 1);
  CHECK(live.stops().front().id == last);
  // A treated weed seen again is not driven to again.
  REQUIRE_FALSE(treated_at.empty());
  CHECK_THROWS_WITH(live.add_weed(treated_at.front()), Catch::Contains("treated already"));
}

TEST_CASE("a live tour among obstacles prices edges by their detours and refuses a weed the robot cannot stand on",
          "[dtsp][live]") {
  using rumex::freespace::Circle;
  using rumex::freespace::FieldShapes;
  using rumex::freespace::FreeSpace;
  // A tree on the straight line between two weeds.
  const std::vector<Weed> weeds{{-4.0, 2.0}, {4.0, 2.0}};
  LiveTourOptions options;
  const auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(FieldShapes{{}, {Circle{{0.0, 2.0}, 1.0}}, {}}, 0.4));
  options.free_space = lengths;
  LiveTour live(weeds, Plan{{0, 1}, {0.0, 0.0}, 0.0}, options);
  CHECK_THROWS_WITH(live.add_weed({0.5, 2.0}), Catch::Contains("cannot stand"));
  // The straight 8 m are blocked: the path counts the detour round the tree.
  CHECK(live.length_m() > 8.5);
  // A weed beside the tree goes between the two, in place of the detour.
  const double before = live.length_m();
  const int id = live.add_weed({0.0, 4.0});
  REQUIRE(live.stops().size() == 3);
  CHECK(live.stops()[1].id == id);
  double free = 0.0;
  for (std::size_t i = 0; i + 1 < live.stops().size(); ++i)
    free += lengths->length_m(live.stops()[i].pose(), live.stops()[i + 1].pose(), 0.55);
  CHECK(live.length_m() == free);
  CHECK(live.length_m() < before + 1.0);
}

TEST_CASE("the live tour names what is wrong with a weed, an id or a plan to adopt", "[dtsp][live]") {
  const std::vector<Weed> weeds = uniform_field(10, 5.0, 5.0, 1);
  const Plan plan = coupled_plan(weeds);
  LiveTour live(weeds, plan);
  CHECK_THROWS_WITH(live.add_weed({std::nan(""), 1.0}), Catch::Contains("finite"));
  CHECK_THROWS_WITH(live.add_weed({2e7, 1.0}), Catch::Contains("largest coordinate"));
  CHECK_THROWS_WITH(live.add_weed({weeds[3].x_m + 1e-4, weeds[3].y_m}), Catch::Contains("within 1 mm of weed 3"));
  CHECK_THROWS_WITH(live.remove_weed(42), Catch::Contains("no weed with id 42"));
  CHECK_THROWS_WITH(live.weed_done(-1), Catch::Contains("no weed with id -1"));
  // An id is never reused: weed 10 is the first one added.
  CHECK(live.add_weed({2.5, 6.0}) == 10);
  live.remove_weed(10);
  CHECK(live.add_weed({2.5, 6.0}) == 11);

  std::vector<LiveStop> other = live.stops();
  other.pop_back();
  CHECK_THROWS_WITH(live.adopt(other), Catch::Contains("tour's weeds"));
  other = live.stops();
  std::swap(other[0], other[1]);
  CHECK_THROWS_WITH(live.adopt(other), Catch::Contains("driven to now"));
  other = live.stops();
  other.back().id = 99;
  CHECK_THROWS_WITH(live.adopt(other), Catch::Contains("exactly the tour's weeds"));
  // Another order of the same weeds is taken only if it is shorter.
  const std::vector<LiveStop> planned = live.stops();
  const double planned_m = live.length_m();
  other = planned;
  std::reverse(other.begin() + 1, other.end());
  CHECK_FALSE(live.adopt(other));  // the plan's reversed: longer
  CHECK(live.length_m() == planned_m);
  CHECK_FALSE(live.adopt(planned));  // the same: not shorter
  // A zigzag through the same weeds, all facing east, takes the plan's
  // order (its first stop kept as the zigzag has it).
  const std::vector<int>& o = plan.order;
  LiveTour zigzag(weeds, Plan{{o[0], o[9], o[1], o[8], o[2], o[7], o[3], o[6], o[4], o[5]}, std::vector<double>(10, 0.0), 0.0});
  const double zigzag_m = zigzag.length_m();
  std::vector<LiveStop> in_plan_order;
  for (std::size_t i = 0; i < o.size(); ++i) in_plan_order.push_back({o[i], weeds[o[i]], plan.headings_rad[i]});
  in_plan_order.front().heading_rad = 0.0;
  CHECK(zigzag.adopt(in_plan_order));
  CHECK(zigzag.length_m() < zigzag_m);
  CHECK(zigzag.stops()[1].id == o[1]);

  Plan short_plan = plan;
  short_plan.order.pop_back();
  CHECK_THROWS_WITH(LiveTour(weeds, short_plan), Catch::Contains("every weed once"));
  LiveTourOptions bad;
  bad.turning_radius_m = 0.0;
  CHECK_THROWS_WITH(LiveTour(weeds, plan, bad), Catch::Contains("turning radius"));
}

TEST_CASE("a plan made before weeds were found or found absent is taken with them put in and left out",
          "[dtsp][live]") {
  // The background search plans the tour as it stood; by the time its plan
  // is ready the camera has found a weed and found a mapped one absent.
  const std::vector<Weed> weeds = uniform_field(10, 5.0, 5.0, 1);
  const Plan plan = coupled_plan(weeds);
  const std::vector<int>& o = plan.order;
  LiveTour zigzag(weeds, Plan{{o[0], o[9], o[1], o[8], o[2], o[7], o[3], o[6], o[4], o[5]}, std::vector<double>(10, 0.0), 0.0});
  std::vector<LiveStop> earlier;  // the search's plan of the ten: the planner's order
  for (std::size_t i = 0; i < o.size(); ++i) earlier.push_back({o[i], weeds[o[i]], plan.headings_rad[i]});
  earlier.front().heading_rad = 0.0;  // the stop driven to keeps its heading

  const int found = zigzag.add_weed({2.5, 6.0});
  zigzag.remove_weed(o[5]);
  const double before_m = zigzag.length_m();
  const std::multiset<int> ids_before = ids_of(zigzag);
  REQUIRE(zigzag.adopt_rebased(earlier));
  CHECK(zigzag.length_m() < before_m);
  CHECK(ids_of(zigzag) == ids_before);  // every weed of the tour once: the found one in, the absent one out
  CHECK(ids_of(zigzag).count(found) == 1);
  CHECK(ids_of(zigzag).count(o[5]) == 0);
  CHECK(zigzag.stops().front().id == o[0]);
  // The plan's weeds come in the plan's order, the found one among them.
  std::vector<int> planned_ids;
  for (const LiveStop& s : zigzag.stops())
    if (s.id != found) planned_ids.push_back(s.id);
  std::vector<int> expected(o.begin(), o.end());
  expected.erase(std::find(expected.begin(), expected.end(), o[5]));
  CHECK(planned_ids == expected);

  // The same plan again is no shorter: the tour stays as it is.
  const std::vector<LiveStop> taken = zigzag.stops();
  const double taken_m = zigzag.length_m();
  CHECK_FALSE(zigzag.adopt_rebased(earlier));
  CHECK(zigzag.stops().size() == taken.size());
  CHECK(zigzag.length_m() == taken_m);
  for (std::size_t i = 0; i < taken.size(); ++i) CHECK(zigzag.stops()[i].id == taken[i].id);

  std::vector<LiveStop> wrong = earlier;
  wrong.front().heading_rad = 1.0;
  CHECK_THROWS_WITH(zigzag.adopt_rebased(wrong), Catch::Contains("driven to now"));
  wrong = earlier;
  wrong.push_back(earlier[3]);
  CHECK_THROWS_WITH(zigzag.adopt_rebased(wrong), Catch::Contains("twice"));
  wrong = earlier;
  wrong.back().heading_rad = std::nan("");
  CHECK_THROWS_WITH(zigzag.adopt_rebased(wrong), Catch::Contains("non-finite heading"));
  CHECK_THROWS_WITH(zigzag.adopt_rebased({}), Catch::Contains("driven to now"));
  // Refused plans leave the tour as it was.
  CHECK(zigzag.length_m() == taken_m);
  for (std::size_t i = 0; i < taken.size(); ++i) CHECK(zigzag.stops()[i].id == taken[i].id);
}
