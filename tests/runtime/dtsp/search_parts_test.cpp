// The coupled search's parts on their own: the exact stretch re-ordering and
// the remove-and-reinsert phase (internal headers of runtime/dtsp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "dubins_costs.hpp"
#include "held_karp.hpp"
#include "kicks.hpp"
#include "local_search.hpp"
#include "neighbours.hpp"
#include "population.hpp"
#include "remove_reinsert.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "tour.hpp"
#include "window_reorder.hpp"

using namespace rumex::dtsp;
using namespace rumex::dtsp::detail;

namespace {

// A tour in index order with random headings: a poor one, on purpose.
Tour scrambled_tour(int n, int k, unsigned seed) {
  std::mt19937 rng(seed);
  Tour t;
  t.order.resize(n);
  std::iota(t.order.begin(), t.order.end(), 0);
  std::shuffle(t.order.begin(), t.order.end(), rng);
  for (int i = 0; i < n; ++i) t.heading.push_back(std::uniform_int_distribution<int>(0, k - 1)(rng));
  return t;
}

bool visits_each_once(const Tour& t, int n) {
  std::vector<int> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  return sorted == all && t.heading.size() == t.order.size();
}

// The shortest stretch through positions a..a+w-1 of t, any order and any
// headings, between the fixed poses before and after: every order by brute
// force, every heading choice by enumeration.
double best_stretch_by_brute_force(const DubinsCosts& c, const Tour& t, int a, int w) {
  const int k = c.headings(), before = t.previous(a), after = t.next(a + w - 1);
  std::vector<int> weeds(t.order.begin() + a, t.order.begin() + a + w);
  std::sort(weeds.begin(), weeds.end());
  double best = 1e300;
  int choices = 1;
  for (int i = 0; i < w; ++i) choices *= k;
  do {
    for (int code = 0; code < choices; ++code) {
      std::vector<int> h(w);
      for (int i = 0, rest = code; i < w; ++i, rest /= k) h[i] = rest % k;
      double total = c(t.order[before], t.heading[before], weeds[0], h[0]) +
                     c(weeds[w - 1], h[w - 1], t.order[after], t.heading[after]);
      for (int i = 0; i + 1 < w; ++i) total += c(weeds[i], h[i], weeds[i + 1], h[i + 1]);
      best = std::min(best, total);
    }
  } while (std::next_permutation(weeds.begin(), weeds.end()));
  return best;
}

}  // namespace

TEST_CASE("re-ordering stretches: never longer, and the last stretch is the exact optimum", "[dtsp][search]") {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const auto weeds = clustered_field(9, 3.0, 3.0, seed);  // one or two patches: loops pay
    const auto near = nearest_weeds(weeds, 8);
    const DubinsCosts c(weeds, 4, 0.5, near);
    Tour t = scrambled_tour(9, 4, seed);
    const double before = length(c, t);
    reorder_windows(c, t, 5);
    INFO("seed " << seed);
    CHECK(visits_each_once(t, 9));
    CHECK(length(c, t) <= before + 1e-9);
    // The last stretch (positions 4..8) is searched last, so nothing moves it after.
    const double last = edge(c, t, 3) + edge(c, t, 4) + edge(c, t, 5) + edge(c, t, 6) + edge(c, t, 7) + edge(c, t, 8);
    CHECK(last == Approx(best_stretch_by_brute_force(c, t, 4, 5)).epsilon(1e-12));
  }
}

TEST_CASE("remove and reinsert: a shorter tour of the same weeds, its length exact, an anchor kept first",
          "[dtsp][search]") {
  const auto weeds = uniform_field(60, 15.0, 15.0, 4);
  const auto near = nearest_weeds(weeds, 12);
  const DubinsCosts c(weeds, 8, 0.5, near);
  for (bool open : {false, true}) {
    Tour t = scrambled_tour(60, 8, 9);
    if (open) {  // pretend weed t.order[0] is an open path's anchor
      t.anchor = t.order[0];
    }
    const double before = length(c, t);
    RemovalSettings settings;
    settings.rounds = 3000;
    settings.start_threshold_edges = 0.1;
    std::mt19937_64 rng(5);
    const double after = remove_and_reinsert(c, near, t, settings, rng);
    INFO((open ? "open" : "closed"));
    CHECK(visits_each_once(t, 60));
    CHECK(after == Approx(length(c, t)).epsilon(1e-12));
    CHECK(after < 0.6 * before);  // from a random order, most of the waste goes
    if (open) CHECK(t.order[0] == t.anchor);
  }
}

namespace {

// A double bridge at fixed cuts (A B C D -> A C B D); returns the weeds at
// the ends of its three new edges.
std::vector<int> bridge_at(Tour& t, int c0, int c1, int c2) {
  Tour kicked;
  kicked.anchor = t.anchor;
  for (auto [from, to] : {std::pair{0, c0}, {c1, c2}, {c0, c1}, {c2, t.size()}}) {
    kicked.order.insert(kicked.order.end(), t.order.begin() + from, t.order.begin() + to);
    kicked.heading.insert(kicked.heading.end(), t.heading.begin() + from, t.heading.begin() + to);
  }
  t = kicked;
  std::vector<int> ends;
  for (int p : {c0, c0 + c2 - c1, c2}) ends.insert(ends.end(), {t.order[p - 1], t.order[p % t.size()]});
  return ends;
}

}  // namespace

TEST_CASE("the search where a kick cut: never longer, every weed once, most of the kick's cost taken back",
          "[dtsp][search]") {
  const auto weeds = clustered_field(90, 8.0, 10.0, 3);
  const auto near = nearest_weeds(weeds, 12);
  const DubinsCosts c(weeds, 10, 0.5, near);
  for (bool open : {false, true}) {
    Tour t = scrambled_tour(90, 10, 4);
    if (open) t.anchor = t.order[0];
    local_search(c, near, t);
    const double optimum = length(c, t);
    int repaired = 0;
    for (int kick = 0; kick < 20; ++kick) {
      Tour kicked = t;
      const std::vector<int> ends = bridge_at(kicked, 5 + kick, 30 + kick, 60 + kick);
      const double after_kick = length(c, kicked);
      local_search_around(c, near, kicked, ends);
      INFO((open ? "open" : "closed") << ", kick " << kick);
      CHECK(visits_each_once(kicked, 90));
      CHECK(length(c, kicked) <= after_kick + 1e-9);
      if (open) CHECK(kicked.order[0] == t.anchor);
      // A kick adds three long edges; the search near them removes most of
      // what they cost (the rest of the tour was a local optimum already).
      repaired += length(c, kicked) - optimum < 0.5 * (after_kick - optimum);
    }
    CHECK(repaired >= 15);
  }
}

TEST_CASE("the search where a kick cut, given every weed, does what a whole local search does", "[dtsp][search]") {
  const auto weeds = uniform_field(60, 15.0, 15.0, 6);
  const auto near = nearest_weeds(weeds, 12);
  const DubinsCosts c(weeds, 8, 0.5, near);
  Tour t = scrambled_tour(60, 8, 2), whole = t;
  std::vector<int> every(60);
  std::iota(every.begin(), every.end(), 0);
  local_search_around(c, near, t, every);
  local_search(c, near, whole);
  CHECK(visits_each_once(t, 60));
  // From a random order both take out most of the waste, to within a few
  // per cent of each other (different move orders, different local optima).
  CHECK(length(c, t) < 1.05 * length(c, whole));
  CHECK(length(c, whole) < 1.05 * length(c, t));
}

TEST_CASE("remove and reinsert with the same seed gives the same tour", "[dtsp][search][determinism]") {
  const auto weeds = clustered_field(48, 8.0, 8.0, 2);
  const auto near = nearest_weeds(weeds, 12);
  const DubinsCosts c(weeds, 10, 0.5, near);
  RemovalSettings settings;
  settings.rounds = 500;
  Tour a = scrambled_tour(48, 10, 3), b = a;
  std::mt19937_64 rng_a(7), rng_b(7);
  remove_and_reinsert(c, near, a, settings, rng_a);
  remove_and_reinsert(c, near, b, settings, rng_b);
  CHECK(a.order == b.order);
  CHECK(a.heading == b.heading);
}

TEST_CASE("the coupled search's Dubins lengths: computed up front, when first asked for, or each time, all exact",
          "[dtsp][search]") {
  // 30 weeds at K = 8 keep a matrix (240 nodes), 501 at K = 10 do not (5010
  // nodes); a 4-weed candidate list leaves most pairs to be computed later.
  for (const auto& [count, k] : {std::pair{30, 8}, std::pair{501, 10}}) {
    const auto weeds = uniform_field(count, 6.0, 6.0, 8);
    const auto near = nearest_weeds(weeds, 4);
    const DubinsCosts c(weeds, k, 0.5, near);
    CHECK(c.stores_all() == (count == 30));
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> weed(0, count - 1), heading(0, k - 1);
    auto check_pair = [&](int a, int b) {
      const int ha = heading(rng), hb = heading(rng);
      const double expected = rumex::dubins::shortest_path({weeds[a].x_m, weeds[a].y_m, c.heading_rad(ha)},
                                                           {weeds[b].x_m, weeds[b].y_m, c.heading_rad(hb)}, 0.5)
                                  .length_m();
      CHECK(c(a, ha, b, hb) == expected);
      CHECK(c(a, ha, b, hb) == expected);  // and again, from wherever it is kept
    };
    for (int trial = 0; trial < 200; ++trial) {
      const int a = weed(rng), b = weed(rng);
      if (a != b) check_pair(a, b);             // mostly not candidates
      check_pair(a, near[a][trial % 4]);         // candidates
    }
  }
}

namespace {

// What the neighbour lists must equal: every other weed sorted by
// (distance, index), the first m.
std::vector<std::vector<int>> nearest_by_scanning(const std::vector<Weed>& w, int m) {
  std::vector<std::vector<int>> near(w.size());
  for (int a = 0; a < static_cast<int>(w.size()); ++a) {
    std::vector<int> others;
    for (int b = 0; b < static_cast<int>(w.size()); ++b)
      if (b != a) others.push_back(b);
    std::sort(others.begin(), others.end(), [&](int x, int y) {
      const double dx = distance(w[a], w[x]), dy = distance(w[a], w[y]);
      return dx != dy ? dx < dy : x < y;
    });
    others.resize(std::min<std::size_t>(m, others.size()));
    near[a] = others;
  }
  return near;
}

}  // namespace

TEST_CASE("the neighbour lists of the tree search are the lists a full scan gives, ties and all", "[dtsp][neighbours]") {
  // A lattice (every distance tied many times over), a random field, patches,
  // and a line (the tree splits along one axis only).
  std::vector<Weed> lattice, line;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 12; ++j) lattice.push_back({0.5 * i, 0.5 * j});
  for (int i = 0; i < 60; ++i) line.push_back({0.25 * i, 3.0});
  const std::vector<std::vector<Weed>> fields{lattice, line, uniform_field_at_paper_density(300, 4),
                                              clustered_field_at_paper_density(300, 5)};
  for (const auto& w : fields)
    for (int m : {1, 6, 12, 40}) {
      INFO(w.size() << " weeds, m = " << m);
      CHECK(nearest_weeds(w, m) == nearest_by_scanning(w, m));
    }
  const std::vector<Weed> two{{0.0, 0.0}, {1.0, 0.0}};
  CHECK(nearest_weeds(two, 12) == std::vector<std::vector<int>>{{1}, {0}});
}

TEST_CASE("the bound's ascent on candidate edges ends where the ascent on all edges does", "[dtsp][bound][long]") {
  // What held_karp_bound does beyond a thousand weeds, against what it does
  // below: both valid bounds (each an exact 1-tree), within 0.2 % here.
  for (const auto& w : {uniform_field_at_paper_density(1200, 8), clustered_field_at_paper_density(1200, 9)}) {
    const double tour = euclidean_tour(w).length_m;
    const double all = held_karp_ascent(w, 300, tour, std::nullopt, Ascent::kAllEdges);
    const double candidates = held_karp_ascent(w, 300, tour, std::nullopt, Ascent::kCandidateEdges);
    INFO(w.size() << " weeds: all edges " << all << " m, candidate edges " << candidates << " m, tour " << tour << " m");
    CHECK(candidates <= tour);
    CHECK(candidates >= 0.998 * all);
  }
}

TEST_CASE("the search's neighbour lists: the 12 nearest on sparse fields, up to 24 where weeds crowd within 2.5 turning radii",
          "[dtsp][search]") {
  // The paper's density at rho = 0.5 m: about one weed within 1.25 m.
  const auto sparse = uniform_field_at_paper_density(150, 2025);
  CHECK(planning_neighbours(sparse, 0.5) == nearest_weeds(sparse, kPlanningNeighbours));
  // Patches of six on 10 m x 15 m at rho = 1 m: some 25 weeds within 2.5 m.
  const auto dense = clustered_field(150, 10.0, 15.0, 1);
  const auto lists = planning_neighbours(dense, 1.0);
  const auto longest = nearest_weeds(dense, kMostPlanningNeighbours);
  REQUIRE(lists.size() == dense.size());
  CHECK(lists[0].size() > static_cast<std::size_t>(kPlanningNeighbours));
  for (std::size_t i = 0; i < lists.size(); ++i) {
    CHECK(lists[i].size() == lists[0].size());  // one m for every weed
    CHECK(std::equal(lists[i].begin(), lists[i].end(), longest[i].begin()));  // the nearest, in order
  }
  // The same field at rho = 0.5 m: the patches alone, 12 do.
  CHECK(planning_neighbours(dense, 0.5)[0].size() <= lists[0].size());
  // Past kDenseNeighboursUpTo weeds, 12 whatever the density: the Dubins costs grow with m.
  const auto many = clustered_field(static_cast<int>(kDenseNeighboursUpTo) + 1, 40.0, 60.0, 2);
  CHECK(planning_neighbours(many, 1.0)[0].size() == static_cast<std::size_t>(kPlanningNeighbours));
}

namespace {

// True if `child` is a stretch of `first` (from the child's first weed after
// an anchor) followed by the other weeds in the order `second` visits them
// after the stretch's last weed: what an order crossover makes.
bool is_order_crossover(const Tour& child, const Tour& first, const Tour& second) {
  const int n = child.size(), from = child.anchor < 0 ? 0 : 1;
  const std::vector<int> in_first = positions(first), in_second = positions(second);
  for (int stretch = 1; from + stretch <= n; ++stretch) {
    const int start = in_first[child.order[from]];
    bool ok = start + stretch <= n;
    for (int i = 0; ok && i < stretch; ++i)
      ok = child.order[from + i] == first.order[start + i] && child.heading[from + i] == first.heading[start + i];
    // The rest: at positions of `second` that rise, counted round the tour
    // from the stretch's last weed.
    const int last = ok ? in_second[child.order[from + stretch - 1]] : 0;
    for (int i = from + stretch, previous = 0; ok && i < n; ++i) {
      const int at = in_second[child.order[i]], offset = (at - last + n) % n;
      ok = offset > previous && child.heading[i] == second.heading[at];
      previous = offset;
    }
    if (ok) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("an order crossover: a stretch of one tour, the other weeds in the other's order, each weed once",
          "[dtsp][search][population]") {
  for (bool open : {false, true}) {
    Tour first = scrambled_tour(30, 8, 1), second = scrambled_tour(30, 8, 2);
    if (open) {  // weed 7 the anchor of both, at position 0
      for (Tour* t : {&first, &second}) {
        std::swap(t->order[0], *std::find(t->order.begin(), t->order.end(), 7));
        t->anchor = 7;
      }
    }
    std::mt19937_64 rng(3);
    int new_tours = 0;  // neither parent's order: most children, since the stretch is seldom the whole tour
    for (int child_number = 0; child_number < 50; ++child_number) {
      const Tour child = order_crossover(first, second, rng);
      INFO((open ? "open" : "closed") << ", child " << child_number);
      CHECK(visits_each_once(child, 30));
      CHECK(child.anchor == first.anchor);
      if (open) CHECK(child.order[0] == 7);
      CHECK(is_order_crossover(child, first, second));
      new_tours += child.order != first.order && child.order != second.order;
    }
    CHECK(new_tours >= 45);
  }
}

TEST_CASE("a child's new edges: none in a parent's own tour, the weeds round a swap in a changed one",
          "[dtsp][search][population]") {
  const Tour first = scrambled_tour(20, 6, 1), second = scrambled_tour(20, 6, 2);
  CHECK(weeds_at_new_edges(first, first, second, 6).empty());
  CHECK(weeds_at_new_edges(second, first, second, 6).empty());
  Tour swapped = first;
  std::swap(swapped.order[5], swapped.order[12]);  // four edges of first's changed, unless second has them
  std::vector<int> ends = weeds_at_new_edges(swapped, first, second, 6);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<int> around_swap;
  for (int i : {4, 5, 6, 11, 12, 13}) around_swap.push_back(swapped.order[i]);
  std::sort(around_swap.begin(), around_swap.end());
  CHECK(ends == around_swap);
}

TEST_CASE("a population of tours: never longer than its first, shorter on a dense field, the same for the same seed",
          "[dtsp][search][population]") {
  const auto weeds = clustered_field(60, 5.0, 6.0, 4);  // most weeds closer than 2 rho
  const auto near = nearest_weeds(weeds, 12);
  const DubinsCosts c(weeds, 10, 0.5, near);
  Tour start = scrambled_tour(60, 10, 5);
  local_search(c, near, start);
  const LengthedTour first{start, length(c, start)};
  const PopulationSettings settings{.members = 6, .bridges_apart = 10, .generations_in_a_row = 30};
  auto evolved = [&](std::uint64_t seed, int* children) {
    std::mt19937_64 rng(seed);
    auto improve = [&](LengthedTour& t) {
      kick_until_stuck(c, near, t, 60, rng, [] { return true; }, [] { return true; });
    };
    auto count = [children] { return ++*children, true; };
    return evolve(c, near, first, settings, rng, improve, count, [] { return true; });
  };
  int asked = 0;
  const LengthedTour a = evolved(11, &asked), b = evolved(11, &asked);
  CHECK(visits_each_once(a.tour, 60));
  CHECK(a.length_m == Approx(length(c, a.tour)).epsilon(1e-12));
  CHECK(a.length_m < first.length_m - 1e-6);  // a local search's optimum is far from the best here
  CHECK(a.tour.order == b.tour.order);
  CHECK(a.tour.heading == b.tour.heading);
  // Asked before each of the five new members and each child: at least the
  // members and the 30 children in a row that end it.
  CHECK(asked >= 2 * (5 + 30));

  // Without kicks, any gain beyond the members' own is the children's: the
  // same members (the same draws), then 100 children in a row or none.
  auto without_kicks = [&](long children_in_a_row) {
    PopulationSettings plain = settings;
    plain.generations_in_a_row = children_in_a_row;
    std::mt19937_64 rng(11);
    return evolve(c, near, first, plain, rng, [](LengthedTour&) {}, [] { return true; }, [] { return true; });
  };
  CHECK(without_kicks(100).length_m < 0.95 * without_kicks(0).length_m);  // measured: 59.92 m against 65.22

  // Told to stop at once: the first, as it was.
  std::mt19937_64 rng(1);
  const LengthedTour kept =
      evolve(c, near, first, settings, rng, [](LengthedTour&) {}, [] { return false; }, [] { return true; });
  CHECK(kept.tour.order == first.tour.order);
  CHECK(kept.length_m == first.length_m);
}

TEST_CASE("a double bridge: every weed once, an anchor kept first, the ends of its three new edges returned",
          "[dtsp][search][kicks]") {
  for (bool open : {false, true}) {
    Tour t = scrambled_tour(40, 6, 8);
    if (open) t.anchor = t.order[0];
    std::mt19937_64 rng(2);
    for (int kick = 0; kick < 30; ++kick) {
      const Tour before = t;
      const std::vector<int> ends = double_bridge(t, rng);
      INFO((open ? "open" : "closed") << ", kick " << kick);
      CHECK(visits_each_once(t, 40));
      if (open) CHECK(t.order[0] == before.order[0]);
      if (ends.empty()) continue;  // two cuts at one place: nothing moved
      REQUIRE(ends.size() == 6);
      const std::vector<int> was = positions(before);
      const std::vector<int> at = positions(t);
      for (std::size_t e = 0; e < 6; e += 2) {
        // Each returned pair is an edge of the kicked tour that the tour before did not have.
        CHECK(t.order[t.next(at[ends[e]])] == ends[e + 1]);
        CHECK(before.order[before.next(was[ends[e]])] != ends[e + 1]);
      }
    }
  }
}

TEST_CASE("kicks end after so many in a row found nothing, or when the caller says stop", "[dtsp][search][kicks]") {
  // Three weeds at K = 4: both directions of the cycle have the same best
  // length (D(a, b) = D(b + pi, a + pi)), so no kick can shorten the tour.
  const auto weeds = uniform_field(3, 2.0, 2.0, 5);
  const auto near = nearest_weeds(weeds, 2);
  const DubinsCosts c(weeds, 4, 0.5, near);
  Tour start{{0, 1, 2}, {0, 0, 0}, -1};
  best_headings(c, start);
  LengthedTour best{start, length(c, start)};
  std::mt19937_64 rng(4);
  int asked = 0;
  CHECK_FALSE(kick_until_stuck(c, near, best, 7, rng, [&] { return ++asked, true; }, [] { return true; }));
  CHECK(asked == 7);
  CHECK(best.tour.order == start.order);

  // On a poor tour of 30 weeds the kicks shorten it, and stop when told.
  const auto field = uniform_field(30, 6.0, 6.0, 7);
  const auto candidates = nearest_weeds(field, 8);
  const DubinsCosts costs(field, 8, 0.5, candidates);
  LengthedTour poor{scrambled_tour(30, 8, 9), 0.0};
  poor.length_m = length(costs, poor.tour);
  const double before = poor.length_m;
  asked = 0;
  CHECK(kick_until_stuck(costs, candidates, poor, 1000000, rng, [&] { return ++asked <= 200; }, [] { return true; }));
  CHECK(asked == 201);  // 200 kicks, then told to stop
  CHECK(poor.length_m < before);
  CHECK(poor.length_m == Approx(length(costs, poor.tour)).epsilon(1e-12));
  CHECK(visits_each_once(poor.tour, 30));
}
