// The global planners: exact optimum on small instances, the ordering of
// bounds and baselines, recomputable lengths, determinism, bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <thread>

#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "../../support/brute_force_gtsp.hpp"

using namespace rumex::dtsp;
using rumex::test::brute_force_dubins;

namespace {

void check_visits_each_once(const std::vector<Weed>& w, const Plan& p) {
  std::vector<int> sorted = p.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < w.size(); ++i) CHECK(sorted[i] == static_cast<int>(i));
  CHECK(p.order.front() == 0);
  CHECK(p.headings_rad.size() == w.size());
}

}  // namespace

TEST_CASE("the coupled planner finds the exact optimum on small instances", "[dtsp][optimum]") {
  int found = 0, instances = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int n = 5 + static_cast<int>(seed % 2);  // 5 or 6 weeds
    const auto w = uniform_field(n, 3.0, 3.0, seed);
    const double optimum = brute_force_dubins(w, 4, 0.5);
    PlanOptions o;
    o.headings = 4;
    o.seed = seed;
    o.rounds = 100;
    o.time_limit_s = 60;
    const Plan p = plan_coupled(w, o);
    INFO("seed " << seed << ": plan " << p.length_m << ", optimum " << optimum);
    CHECK(p.length_m >= optimum - 1e-9);  // nothing beats the optimum
    found += p.length_m <= optimum + 1e-9;
    ++instances;
  }
  CHECK(found == instances);
}

TEST_CASE("bound <= Euclidean tour <= coupled <= decoupled on a dense field", "[dtsp][baselines]") {
  const auto w = uniform_field(40, 6.0, 8.0, 7);  // the paper's density: 150 weeds on 20 m x 60 m is sparser
  PlanOptions o;
  o.rounds = 50;
  o.time_limit_s = 60;
  const Plan coupled = plan_coupled(w, o);
  const Plan decoupled = plan_decoupled(w, o);
  const EuclideanTour euclid = euclidean_tour(w);
  const double bound = held_karp_bound(w);
  check_visits_each_once(w, coupled);
  check_visits_each_once(w, decoupled);
  CHECK(bound <= euclid.length_m + 1e-9);
  CHECK(bound >= 0.97 * euclid.length_m);  // Held-Karp is typically within 1-2 % of optimal
  CHECK(euclid.length_m <= coupled.length_m);
  CHECK(coupled.length_m < decoupled.length_m);
  // Lengths are the closed Dubins tours through exactly the reported poses.
  CHECK(coupled.length_m == Approx(dubins_tour_length(w, coupled.order, coupled.headings_rad, 0.5)).epsilon(1e-12));
  CHECK(decoupled.length_m ==
        Approx(dubins_tour_length(w, decoupled.order, decoupled.headings_rad, 0.5)).epsilon(1e-12));
}

TEST_CASE("same field, options and seed give the same plan", "[dtsp][determinism]") {
  const auto w = uniform_field(25, 5.0, 5.0, 3);
  PlanOptions o;
  o.rounds = 30;
  o.time_limit_s = 60;
  for (int population : {0, 6}) {
    o.population = population;
    o.generations = 20;  // ended by its children, not the clock
    const Plan a = plan_coupled(w, o), b = plan_coupled(w, o);
    INFO("population " << population);
    CHECK(a.order == b.order);
    CHECK(a.headings_rad == b.headings_rad);
    CHECK(a.length_m == b.length_m);
  }
}

TEST_CASE("the Held-Karp bound is exact when the best 1-tree is a tour", "[dtsp][bound]") {
  // Points on a circle: the optimal tour is the polygon, and the bound meets it.
  std::vector<Weed> w;
  for (int i = 0; i < 12; ++i) w.push_back({std::cos(i * std::numbers::pi / 6), std::sin(i * std::numbers::pi / 6)});
  const double polygon = 12 * 2 * std::sin(std::numbers::pi / 12);
  CHECK(euclidean_tour(w).length_m == Approx(polygon).epsilon(1e-12));
  CHECK(held_karp_bound(w) == Approx(polygon).epsilon(1e-6));
}

TEST_CASE("a bound whose ascent is cut short is weaker, never invalid", "[dtsp][bound][long]") {
  for (const auto& w : {uniform_field_at_paper_density(1500, 8), clustered_field_at_paper_density(1500, 9)}) {
    const EuclideanTour euclid = euclidean_tour(w);
    const double bound = held_karp_bound(w, 300, euclid.length_m);
    CHECK(bound <= euclid.length_m);
    const double cut = held_karp_bound(w, 300, euclid.length_m, std::chrono::steady_clock::now());
    CHECK(cut > 0.0);
    CHECK(cut <= bound);
  }
}

TEST_CASE("a refinement whose deadline has passed keeps the plan; one with time to spare refines as without",
          "[dtsp][refine]") {
  const auto w = uniform_field(40, 6.0, 8.0, 5);
  PlanOptions o;
  o.rounds = 20;
  o.time_limit_s = 60;
  const Plan plan = plan_coupled(w, o);
  const Plan free = refine_headings(w, plan, 40, o.turning_radius_m);
  CHECK(free.fine_headings == 40);
  CHECK(free.length_m <= plan.length_m);
  const Plan late =
      refine_headings(w, plan, 40, o.turning_radius_m, std::nullopt, nullptr, std::chrono::steady_clock::now());
  CHECK(late.headings_rad == plan.headings_rad);
  CHECK(late.fine_headings == 0);
  const Plan early = refine_headings(w, plan, 40, o.turning_radius_m, std::nullopt, nullptr,
                                     std::chrono::steady_clock::now() + std::chrono::hours(1));
  CHECK(early.headings_rad == free.headings_rad);
  CHECK(early.length_m == free.length_m);
}

TEST_CASE("refining from fewer headings than the plan's, or from no multiple of them, never lengthens it",
          "[dtsp][refine]") {
  const auto w = uniform_field(40, 6.0, 8.0, 5);
  PlanOptions o;
  o.rounds = 20;
  o.time_limit_s = 60;
  const Plan plan = plan_coupled(w, o);  // K = 10
  for (int fine : {3, 7, 15}) {
    INFO(fine << " fine headings");
    CHECK(refine_headings(w, plan, fine, o.turning_radius_m).length_m <= plan.length_m);
  }
}

TEST_CASE("beyond a thousand weeds a closed tour's headings are refined along it from its first weed",
          "[dtsp][refine]") {
  const auto w = uniform_field_at_paper_density(1100, 3);
  Plan start;
  start.order = euclidean_tour(w).order;
  start.headings_rad.assign(start.order.size(), 0.0);
  start.length_m = dubins_tour_length(w, start.order, start.headings_rad, 0.5);
  const Plan refined = refine_headings(w, start, 8, 0.5);
  CHECK(refined.fine_headings == 8);
  CHECK(refined.headings_rad.front() == start.headings_rad.front());  // the cut keeps its heading
  CHECK(refined.length_m < start.length_m);
  CHECK(refined.length_m == Approx(dubins_tour_length(w, refined.order, refined.headings_rad, 0.5)).epsilon(1e-12));
}

TEST_CASE("the coupled plan says where its time went", "[dtsp][phases]") {
  const auto w = uniform_field(30, 5.0, 7.0, 2);
  PlanOptions o;
  o.rounds = 10;
  o.time_limit_s = 60;
  const Plan plan = plan_coupled(w, o);
  std::vector<std::string> names;
  for (const PhaseSeconds& p : plan.phases) names.push_back(p.name);
  CHECK(names == std::vector<std::string>{"neighbour lists", "Dubins costs", "first local search", "search"});
}

TEST_CASE("the planners refuse bad fields and options", "[dtsp][errors]") {
  PlanOptions o;
  CHECK_THROWS_WITH(plan_coupled({{0, 0}}, o), Catch::Contains("at least 2 weeds"));
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {std::nan(""), 1}}, o), Catch::Contains("weed 1") && Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}, {0, 0}}, o), Catch::Contains("weeds 0 and 2"));
  o.turning_radius_m = 0.0;
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}}, o), Catch::Contains("turning radius"));
  o.turning_radius_m = 0.5;
  o.headings = 0;
  CHECK_THROWS_WITH(plan_decoupled({{0, 0}, {1, 1}}, o), Catch::Contains("at least 1"));
  o.headings = 4;
  o.removal_rounds = -2;
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}}, o), Catch::Contains("removal rounds"));
  o.removal_rounds = -1;
  o.population = -1;
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}}, o), Catch::Contains("population"));
  o.population = 8;
  o.generations = 0;
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}}, o), Catch::Contains("generations"));
}

TEST_CASE("coordinates beyond 1e7 m are refused, not planned with infinite distances", "[dtsp][errors]") {
  // Above about 1.3e154 m a squared distance overflows to infinity; the
  // nearest-neighbour start then found no neighbour and wrote out of bounds.
  const std::vector<Weed> far{{0, 0}, {1e155, 0}, {0, 1e155}};
  CHECK_THROWS_WITH(euclidean_tour(far), Catch::Contains("weed 1") && Catch::Contains("beyond 1e7 m"));
  CHECK_THROWS_WITH(plan_coupled({{0, 0}, {1, 1}, {1e150, 0}}, PlanOptions{}), Catch::Contains("weed 2"));
  CHECK_NOTHROW(euclidean_tour({{0, 0}, {1, 1}, {-1e7, 1e7}}));  // the bound itself is allowed
}

TEST_CASE("refining the headings on a finer set never lengthens the plan and usually shortens it", "[dtsp][refine]") {
  const auto w = uniform_field(30, 5.0, 7.0, 11);
  PlanOptions o;
  o.rounds = 30;
  o.time_limit_s = 60;
  const Plan coarse = plan_coupled(w, o);  // K = 10
  const Plan fine = refine_headings(w, coarse, 60, o.turning_radius_m);
  CHECK(fine.order == coarse.order);
  CHECK(fine.length_m <= coarse.length_m + 1e-9);  // 60 is a multiple of 10: the coarse headings are candidates
  CHECK(fine.length_m < coarse.length_m - 1e-3);
  CHECK(fine.length_m == Approx(dubins_tour_length(w, fine.order, fine.headings_rad, 0.5)).epsilon(1e-12));
}


TEST_CASE("open paths from the robot's pose: the exact optimum on small instances, with and without an end pose",
          "[dtsp][optimum][open]") {
  int found = 0, instances = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int n = 5;
    const auto w = uniform_field(n, 3.0, 3.0, seed);
    OpenEnds ends{{-1.0, -1.0, 0.3 * static_cast<double>(seed)}, std::nullopt};
    if (seed % 2 == 0) ends.end = rumex::dubins::Pose{4.0, 4.0, 1.0};
    const double optimum = brute_force_dubins(w, 4, 0.5, ends);
    PlanOptions o;
    o.headings = 4;
    o.seed = seed;
    o.rounds = 100;
    o.time_limit_s = 60;
    o.open = ends;
    const Plan p = plan_coupled(w, o);
    INFO("seed " << seed << ": plan " << p.length_m << ", optimum " << optimum);
    CHECK_FALSE(p.closed);
    std::vector<int> sorted = p.order;
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted == std::vector<int>{0, 1, 2, 3, 4});
    CHECK(p.length_m == Approx(dubins_path_length(w, p.order, p.headings_rad, 0.5, ends)).epsilon(1e-12));
    CHECK(p.length_m >= optimum - 1e-9);
    found += p.length_m <= optimum + 1e-9;
    ++instances;
  }
  CHECK(found == instances);
}

TEST_CASE("refining an open path's headings never lengthens it", "[dtsp][open][refine]") {
  const auto w = uniform_field(30, 6.0, 8.0, 3);
  PlanOptions o;
  o.headings = 8;
  o.open = OpenEnds{{0.0, -1.0, 1.57}, std::nullopt};
  const Plan p = plan_coupled(w, o);
  const Plan refined = refine_headings(w, p, 32, o.turning_radius_m, o.open);  // 32: a multiple of 8
  CHECK_FALSE(refined.closed);
  CHECK(refined.order == p.order);
  CHECK(refined.length_m <= p.length_m + 1e-9);
  CHECK(refined.length_m == Approx(dubins_path_length(w, refined.order, refined.headings_rad, 0.5, *o.open)));
}

TEST_CASE("a Euclidean tour computed once serves every planner, and a wrong one is refused", "[dtsp][reuse]") {
  const auto w = uniform_field(30, 8.0, 8.0, 11);
  PlanOptions o;
  o.rounds = 20;
  o.time_limit_s = 60;
  const EuclideanTour euclid = euclidean_tour(w);
  PlanOptions given = o;
  given.euclidean_order = euclid.order;
  const Plan coupled = plan_coupled(w, o), coupled_given = plan_coupled(w, given);
  CHECK(coupled_given.order == coupled.order);
  CHECK(coupled_given.length_m == coupled.length_m);
  CHECK(plan_decoupled(w, given).length_m == plan_decoupled(w, o).length_m);
  CHECK(plan_euclidean(w, given).order == euclid.order);
  CHECK(held_karp_bound(w, 300, euclid.length_m) == held_karp_bound(w));

  PlanOptions wrong = o;
  wrong.euclidean_order = euclid.order;
  wrong.euclidean_order.pop_back();
  CHECK_THROWS_WITH(plan_coupled(w, wrong), Catch::Contains("euclidean_order must list every weed exactly once"));
  wrong.euclidean_order.push_back(wrong.euclidean_order.front());  // a duplicate instead of the missing weed
  CHECK_THROWS_WITH(plan_decoupled(w, wrong), Catch::Contains("euclidean_order"));
  CHECK_THROWS_WITH(plan_euclidean(w, wrong), Catch::Contains("euclidean_order"));
  CHECK_THROWS_WITH(held_karp_bound(w, 300, -1.0), Catch::Contains("positive"));
}

TEST_CASE("tiny fields and few headings: every phase of the coupled search copes", "[dtsp][edge]") {
  // Below the sizes where the search's phases switch on (stretches of six,
  // removal of up to twelve), with K odd (no reversal) and K = 1.
  for (int n = 2; n <= 9; ++n) {
    for (int k : {1, 2, 3}) {
      for (const auto& [open, population] : {std::pair{false, 0}, {true, 0}, {false, 4}, {true, 4}}) {
        const auto w = uniform_field(n, 2.0, 2.0, static_cast<std::uint64_t>(10 * n + k));
        PlanOptions o;
        o.headings = k;
        o.rounds = 5;
        o.population = population;
        o.generations = 5;
        o.time_limit_s = 60;
        if (open) o.open = OpenEnds{{-1.0, -1.0, 0.0}, std::nullopt};
        const Plan p = plan_coupled(w, o);
        INFO("n " << n << ", K " << k << (open ? ", open" : ", closed") << ", population " << population);
        std::vector<int> sorted = p.order;
        std::sort(sorted.begin(), sorted.end());
        for (int i = 0; i < n; ++i) CHECK(sorted[i] == i);
        const double recomputed = open ? dubins_path_length(w, p.order, p.headings_rad, 0.5, *o.open)
                                       : dubins_tour_length(w, p.order, p.headings_rad, 0.5);
        CHECK(p.length_m == Approx(recomputed).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("a coupled search on one thread: one search, seeded, a tour of every weed", "[dtsp][coupled][one-thread]") {
  const std::vector<Weed> weeds = clustered_field(40, 8.0, 8.0, 6);
  PlanOptions o;
  o.rounds = 30;
  o.time_limit_s = 1e6;  // ended by its rounds
  o.threads = 1;
  const Plan one = plan_coupled(weeds, o);
  CHECK(plan_coupled(weeds, o).order == one.order);
  std::vector<int> sorted = one.order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 40; ++i) CHECK(sorted[i] == i);
  CHECK(one.length_m == Approx(dubins_tour_length(weeds, one.order, one.headings_rad, o.turning_radius_m)));
  // Two threads run that search and a second with seed + 1: never longer.
  o.threads = 2;
  CHECK(plan_coupled(weeds, o).length_m <= one.length_m + 1e-9);
  o.threads = 3;
  CHECK_THROWS_WITH(plan_coupled(weeds, o), Catch::Contains("threads must be 1 or 2"));
}

TEST_CASE("a search paused by its caller ends as one that was not: the pause is not search time",
          "[dtsp][coupled][one-thread]") {
  const std::vector<Weed> weeds = clustered_field(30, 8.0, 8.0, 5);
  PlanOptions o;
  // Rounds that end the search in a hundredth of a second (the
  // remove-and-reinsert rounds too: by default they run to a share of the
  // limit), far inside the limit even under a sanitizer (a tenth there).
  o.rounds = 20;
  o.removal_rounds = 200;
  o.threads = 1;
  o.time_limit_s = 3.0;
  const Plan unpaused = plan_coupled(weeds, o);
  // Paused longer than the whole limit at its first clock read (as while the
  // controller solves): were the pause counted, the search would stop at once.
  int reads = 0;
  o.pause_point = [&reads] {
    if (reads++ == 0) std::this_thread::sleep_for(std::chrono::milliseconds(3500));
  };
  const Plan paused = plan_coupled(weeds, o);
  CHECK(reads > 100);  // every kick reads the clock
  CHECK(paused.order == unpaused.order);
  CHECK(paused.headings_rad == unpaused.headings_rad);
  // The pause is for one search on one thread.
  o.threads = 2;
  CHECK_THROWS_WITH(plan_coupled(weeds, o), Catch::Contains("a pause point needs threads = 1"));
}

TEST_CASE("the set-up's Dubins lengths and the heading refinement pause where their caller may hold them",
          "[dtsp][coupled][one-thread]") {
  // A robot's background search stands still while the controller solves:
  // its set-up (the lengths to every weed's neighbours, a matrix of 18 MB at
  // 150 weeds) and its refinement too, not only its kicks.
  const std::vector<Weed> weeds = uniform_field(200, 20.0, 20.0, 3);
  PlanOptions o;
  o.rounds = 0;  // the set-up and the first local search, no kicks
  o.removal_rounds = 0;
  o.threads = 1;
  o.time_limit_s = 1e6;
  int calls = 0;
  o.pause_point = [&calls] { ++calls; };
  const Plan plan = plan_coupled(weeds, o);
  // Once a weed, and once for each 512 kB of the length matrix's first
  // fill ((200 K)^2 doubles); the search's own clock reads of a local
  // search without kicks come on top.
  const long matrix_bytes = 8L * (200L * o.headings) * (200L * o.headings);
  const long blocks = (matrix_bytes + 512 * 1024 - 1) / (512 * 1024);
  CHECK(calls >= 200 + blocks);

  // The refinement: before each weed's pair lengths, closed and open, and
  // with a deadline before each weed of its timing probe too.
  const auto far_off = std::chrono::steady_clock::now() + std::chrono::hours(24);
  CHECK_THROWS_WITH(refine_headings(weeds, plan, 20, o.turning_radius_m, std::nullopt, nullptr, std::nullopt, [] {}),
                    Catch::Contains("a pause point needs one core"));
  const OneCoreScope one_core;  // all of them on this thread
  for (const bool open : {false, true})
    for (const bool with_deadline : {false, true}) {
      INFO((open ? "open" : "closed") << (with_deadline ? ", with a deadline" : ""));
      calls = 0;
      const std::optional<OpenEnds> ends = open ? std::optional{OpenEnds{{-1.0, 0.0, 0.0}, std::nullopt}} : std::nullopt;
      const auto deadline = with_deadline ? std::optional{far_off} : std::nullopt;
      const Plan refined = refine_headings(weeds, plan, 20, o.turning_radius_m, ends, nullptr, deadline,
                                           [&calls] { ++calls; });
      CHECK(calls == (with_deadline ? 400 : 200));
      CHECK(refined.order == plan.order);
    }
}

TEST_CASE("a search started from a tour's own order never ends longer than that tour", "[dtsp][coupled][start]") {
  // What a robot's background search does: improve the tour it drives
  // rather than start over from the straight-line order.
  const std::vector<Weed> weeds = clustered_field(60, 8.0, 8.0, 4);
  for (const bool open : {false, true}) {
    INFO((open ? "open path" : "closed tour"));
    PlanOptions strong;
    strong.rounds = 200;
    strong.time_limit_s = 1e6;  // ended by its rounds
    if (open) strong.open = OpenEnds{{-1.0, 0.0, 0.0}, std::nullopt};
    const Plan good = plan_coupled(weeds, strong);

    PlanOptions quick = strong;  // the local search alone: no rounds, no kicks
    quick.rounds = 0;
    quick.removal_rounds = 0;
    quick.threads = 1;
    const Plan from_scratch = plan_coupled(weeds, quick);
    quick.start_order = good.order;
    const Plan from_good = plan_coupled(weeds, quick);
    CHECK(from_good.length_m <= good.length_m + 1e-9);
    CHECK(from_good.length_m < from_scratch.length_m);
    std::vector<int> sorted = from_good.order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 60; ++i) CHECK(sorted[i] == i);

    quick.start_order.pop_back();
    CHECK_THROWS_WITH(plan_coupled(weeds, quick), Catch::Contains("start_order must list every weed exactly once"));
  }
}

TEST_CASE("under a OneCoreScope the planners keep to the calling thread", "[dtsp][coupled][one-thread]") {
  // Seen through the coupled search: on two cores it runs a second search
  // (seed + 1) beside the first, on one it runs the first alone.
  const std::vector<Weed> weeds = clustered_field(40, 8.0, 8.0, 1);
  PlanOptions o;
  o.rounds = 30;
  o.time_limit_s = 1e6;  // ended by its rounds
  o.threads = 1;
  const Plan one = plan_coupled(weeds, o);
  o.threads = 2;
  const Plan two = plan_coupled(weeds, o);
  REQUIRE(two.length_m < one.length_m);  // the second search found a shorter tour on this field
  {
    const OneCoreScope scope;
    const Plan scoped = plan_coupled(weeds, o);
    CHECK(scoped.order == one.order);
    CHECK(scoped.length_m == one.length_m);
  }
  CHECK(plan_coupled(weeds, o).length_m == two.length_m);  // gone with the scope
}
