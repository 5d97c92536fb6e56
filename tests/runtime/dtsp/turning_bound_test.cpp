// The turning bound: never above the exact optimum (hundreds of small fields,
// closed and open), well above the Held-Karp bound where turning is most of
// a tour, and a bound still when its clock runs out.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../../support/sanitized.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/dtsp/turning_bound.hpp"
#include "split_tree.hpp"
#include "turning_charges.hpp"

using namespace rumex::dtsp;

namespace {

struct SmallField {
  std::vector<Weed> weeds;
  PlanOptions plan;
  TurningBoundOptions bound;
};

// Seeded fields of 3-9 weeds, 2-8 headings, radii from a fifth of the field
// to four times it, few candidates and none by radius on every other field
// (so that weeds beyond them are priced by the straight line), every third
// one an open path, half of those with an end pose.
SmallField small_field(std::mt19937_64& rng, int index) {
  const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  SmallField f;
  const int n = 3 + static_cast<int>(rng() % 7);
  const int k = 2 + static_cast<int>(rng() % 7);
  const double side = uniform(0.5, 6.0);
  for (int i = 0; i < n; ++i) f.weeds.push_back({uniform(0.0, side), uniform(0.0, side)});
  f.plan.turning_radius_m = uniform(0.2, 2.0);
  f.plan.headings = k;
  f.bound.turning_radius_m = f.plan.turning_radius_m;
  f.bound.headings_rad = candidate_headings(k);
  f.bound.candidates = 1 + static_cast<int>(rng() % 6);
  if (index % 2 == 1) f.bound.candidate_radii = 0.0;
  if (index % 3 == 0) {
    OpenEnds ends{{-1.0, -1.0, uniform(-3.0, 3.0)}, std::nullopt};
    if (index % 2 == 0) ends.end = rumex::dubins::Pose{side + 1.0, side, uniform(-3.0, 3.0)};
    f.plan.open = ends;
    f.bound.open = ends;
  }
  return f;
}

// Bound options at K headings with few candidates (none by radius), for the
// tests of the parts.
TurningBoundOptions few_candidates(int headings, int candidates, double turning_radius_m = 0.5) {
  TurningBoundOptions b;
  b.turning_radius_m = turning_radius_m;
  b.headings_rad = candidate_headings(headings);
  b.candidates = candidates;
  b.candidate_radii = 0.0;
  return b;
}

}  // namespace

TEST_CASE("no tour at the candidate headings is shorter than the turning bound: 400 small fields against the exact optimum",
          "[dtsp][turning_bound][long]") {
  std::mt19937_64 rng(2026);
  int closed = 0;
  double bound_share = 0.0, held_karp_share = 0.0;  // of the optimum, summed over the closed fields
  for (int index = 0; index < rumex::test::cases(400, 100); ++index) {
    const SmallField f = small_field(rng, index);
    const double optimum = plan_exact(f.weeds, f.plan).length_m;
    const TurningBound bound = turning_bound(f.weeds, f.bound);
    INFO("field " << index << ": " << f.weeds.size() << " weeds, K " << f.plan.headings << ", rho "
                  << f.plan.turning_radius_m << (f.plan.open ? ", open" : ", closed"));
    REQUIRE(bound.length_m <= optimum + 1e-9);
    REQUIRE(bound.length_m > 0.0);
    if (!f.plan.open) {
      ++closed;
      const double held_karp = held_karp_bound(f.weeds);
      REQUIRE(bound.length_m >= held_karp - 1e-9);  // the Euclidean part alone is one of its candidates
      bound_share += bound.length_m / optimum;
      held_karp_share += held_karp / optimum;
    }
  }
  // On fields of a few turning radii, turning is much of every tour: the
  // Held-Karp bound is 37 % of the optimum on average, the turning bound 91 %.
  INFO("of the optimum on average: Held-Karp " << held_karp_share / closed << ", turning " << bound_share / closed);
  CHECK(bound_share / closed >= held_karp_share / closed + 0.4);
}

TEST_CASE("where turning is most of the tour, the turning bound closes most of the gap between Held-Karp and the plan",
          "[dtsp][turning_bound][long]") {
  // Patches of six weeds within 1.2 m, turning radius 1 m: the coupled plan
  // is 2.5 x the Held-Karp bound.
  const std::vector<Weed> weeds = clustered_field_at_paper_density(150, 2025);
  PlanOptions o;
  o.turning_radius_m = 1.0;
  o.time_limit_s = 1e6;  // ended by its rounds: the same plan on any machine
  // Few kicks: the default's cost 20 s here (minutes under the sanitizers),
  // and a longer plan only widens the gap the bound has to close.
  o.rounds = 20;
  const Plan plan = plan_coupled(weeds, o);
  const double held_karp = held_karp_bound(weeds);
  TurningBoundOptions b;
  b.turning_radius_m = 1.0;
  b.headings_rad = candidate_headings(o.headings);
  b.held_karp_m = held_karp;
  b.tour_length_m = plan.length_m;
  const TurningBound bound = turning_bound(weeds, b);
  INFO("Held-Karp " << held_karp << " m, turning bound " << bound.length_m << " m, plan " << plan.length_m << " m");
  CHECK(plan.length_m > 2.0 * held_karp);
  CHECK(bound.length_m <= plan.length_m);
  CHECK(bound.length_m - held_karp >= 0.5 * (plan.length_m - held_karp));

  // The same field as an open path from beside it: the split with the
  // start and the end as two more nodes (the straight line's spanning tree
  // is under half the plan here).
  o.open = OpenEnds{{-1.0, -1.0, 0.5}, std::nullopt};
  const Plan path = plan_coupled(weeds, o);
  b.open = o.open;
  b.held_karp_m.reset();
  b.tour_length_m = path.length_m;
  const TurningBound open_bound = turning_bound(weeds, b);
  INFO("open: turning bound " << open_bound.length_m << " m, plan " << path.length_m << " m");
  CHECK(open_bound.length_m <= path.length_m);
  CHECK(open_bound.length_m >= 0.85 * path.length_m);
}

TEST_CASE("a turning bound whose deadline has passed is the Held-Karp bound, and says it was not charged",
          "[dtsp][turning_bound]") {
  const std::vector<Weed> weeds = clustered_field(9, 3.0, 3.0, 7);
  TurningBoundOptions b;
  b.turning_radius_m = 0.8;
  b.headings_rad = candidate_headings(6);
  b.held_karp_m = held_karp_bound(weeds);
  const TurningBound full = turning_bound(weeds, b);
  CHECK(full.charged);
  CHECK(full.length_m > *b.held_karp_m);
  b.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const TurningBound cut = turning_bound(weeds, b);
  CHECK_FALSE(cut.charged);
  CHECK(cut.steps == 0);
  CHECK(cut.length_m == *b.held_karp_m);
}

TEST_CASE("the charges' lengths into a weed are the Dubins lengths from its candidates", "[dtsp][turning_bound]") {
  // (into is out_of's table at the far end, transposed: one Dubins path per ordered node pair)
  const std::vector<Weed> weeds = uniform_field(12, 4.0, 4.0, 9);
  const TurningBoundOptions b = few_candidates(5, 3, 0.7);
  const detail::Lengths l = detail::lengths_of(weeds, b).value();
  for (int i = 0; i < l.n; ++i)
    for (int c = l.first[i]; c < l.first[i + 1]; ++c)
      for (int h = 0; h < l.k; ++h)
        for (int g = 0; g < l.k; ++g) {
          const Weed& from = weeds[l.other[c]];
          const rumex::dubins::Pose there{from.x_m, from.y_m, b.headings_rad[g]};
          const rumex::dubins::Pose here{weeds[i].x_m, weeds[i].y_m, b.headings_rad[h]};
          const double into = rumex::dubins::shortest_path(there, here, 0.7).length_m();
          const double out_of = rumex::dubins::shortest_path(here, there, 0.7).length_m();
          CHECK(l.into[l.at(c, h) + g] <= into);
          CHECK(l.into[l.at(c, h) + g] == Approx(into).epsilon(1e-6));
          CHECK(l.out_of[l.at(c, h) + g] <= out_of);
          CHECK(l.out_of[l.at(c, h) + g] == Approx(out_of).epsilon(1e-6));
        }
}

TEST_CASE("with every pair's share on the tree side, the split 1-tree is the Euclidean 1-tree", "[dtsp][turning_bound]") {
  const std::vector<Weed> weeds = uniform_field(40, 10.0, 10.0, 3);
  const detail::Lengths lengths = detail::lengths_of(weeds, few_candidates(2, 5)).value();
  const detail::Pairs pairs = detail::pairs_of(lengths);
  std::vector<int> degree(weeds.size());
  std::vector<char> used(pairs.count);
  const std::vector<double> no_penalty(weeds.size(), 0.0);
  const double tree = detail::split_one_tree(weeds, lengths, pairs, pairs.line_m, 1.0, no_penalty, degree, used);
  CHECK(tree == Approx(held_karp_bound(weeds, 1)).epsilon(1e-12));  // its first step: the 1-tree at pi = 0
  int degrees = 0;
  for (int d : degree) degrees += d;
  CHECK(degrees == 2 * static_cast<int>(weeds.size()));
}

TEST_CASE("every pair of candidates is a candidate from both of its weeds", "[dtsp][turning_bound]") {
  const std::vector<Weed> weeds = clustered_field(60, 8.0, 8.0, 5);
  TurningBoundOptions b = few_candidates(3, 4);
  b.candidate_radii = 3.0;  // and those within 1.5 m: lists of many lengths, most pairs one-sided
  const detail::Lengths l = detail::lengths_of(weeds, b).value();
  const detail::Pairs pairs = detail::pairs_of(l);
  std::vector<int> ends(pairs.count, 0);
  for (int slot = 0; slot < l.slots(); ++slot) {
    REQUIRE(pairs.id[slot] >= 0);
    ++ends[pairs.id[slot]];
  }
  for (int count : ends) CHECK(count == 2);
  // And no weed outside a weed's slots is nearer than its far_m.
  for (int i = 0; i < l.n; ++i)
    for (int j = 0; j < l.n; ++j) {
      if (j == i) continue;
      bool slot = false;
      for (int c = l.first[i]; c < l.first[i + 1]; ++c) slot = slot || l.other[c] == j;
      const double dx = weeds[i].x_m - weeds[j].x_m, dy = weeds[i].y_m - weeds[j].y_m;
      if (!slot) CHECK(std::sqrt(dx * dx + dy * dy) >= l.far_m[i]);  // as the library measures
    }
}

TEST_CASE("the turning bound refuses what it cannot bound, naming the option", "[dtsp][turning_bound]") {
  const std::vector<Weed> weeds = uniform_field(5, 3.0, 3.0, 1);
  const auto refused = [&](TurningBoundOptions b, const std::string& words) {
    CHECK_THROWS_WITH(turning_bound(weeds, b), Catch::Contains(words));
  };
  TurningBoundOptions good;
  good.headings_rad = candidate_headings(4);
  TurningBoundOptions b = good;
  b.headings_rad.clear();
  refused(b, "heading");
  b = good;
  b.headings_rad[1] = std::numeric_limits<double>::quiet_NaN();
  refused(b, "headings must be finite");
  b = good;
  b.turning_radius_m = 0.0;
  refused(b, "turning radius");
  b = good;
  b.iterations = 0;
  refused(b, "iterations");
  b = good;
  b.held_karp_m = -1.0;
  refused(b, "held_karp_m");
  b = good;
  b.open = OpenEnds{{std::numeric_limits<double>::infinity(), 0.0, 0.0}, std::nullopt};
  refused(b, "ends must be finite");
  CHECK_THROWS(turning_bound({{0.0, 0.0}}, good));  // one weed: no tour
  CHECK_THROWS(candidate_headings(0));
  const std::vector<double> four = candidate_headings(4);
  REQUIRE(four.size() == 4);
  CHECK(four[1] == Approx(std::numbers::pi / 2));
  CHECK(four[3] == Approx(3 * std::numbers::pi / 2));
}
