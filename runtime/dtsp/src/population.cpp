// A small population of tours recombined by order crossover, each child
// searched where it is new and kicked before it may replace the longest
// member.
#include "population.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <utility>

#include "kicks.hpp"
#include "local_search.hpp"

namespace rumex::dtsp::detail {

std::vector<int> weeds_at_new_edges(const Tour& child, const Tour& first, const Tour& second, int headings) {
  const auto n = static_cast<std::int64_t>(child.size());
  auto key = [&](const Tour& t, int i) {
    const int j = t.next(i);
    return ((t.order[i] * std::int64_t{headings} + t.heading[i]) * n + t.order[j]) * headings + t.heading[j];
  };
  std::unordered_set<std::int64_t> parents;
  for (const Tour* t : {&first, &second})
    for (int i = 0; i < t->size(); ++i) parents.insert(key(*t, i));
  std::vector<int> ends;
  for (int i = 0; i < child.size(); ++i)
    if (!parents.count(key(child, i))) ends.insert(ends.end(), {child.order[i], child.order[child.next(i)]});
  return ends;
}

Tour order_crossover(const Tour& first, const Tour& second, std::mt19937_64& rng) {
  const int n = first.size();
  const int from = first.anchor < 0 ? 0 : 1;
  Tour child;
  child.anchor = first.anchor;
  if (n <= from) return first;
  std::vector<char> taken(n, 0);
  if (first.anchor >= 0) {
    child.order.push_back(first.anchor);
    child.heading.push_back(first.heading[0]);
    taken[first.anchor] = 1;
  }
  std::uniform_int_distribution<int> pick(from, n - 1);
  int a = pick(rng), b = pick(rng);
  if (a > b) std::swap(a, b);
  for (int i = a; i <= b; ++i) {
    child.order.push_back(first.order[i]);
    child.heading.push_back(first.heading[i]);
    taken[first.order[i]] = 1;
  }
  const std::vector<int> in_second = positions(second);
  const int last = in_second[first.order[b]];
  for (int step = 1; step < n; ++step) {
    const int i = (last + step) % n;
    if (taken[second.order[i]]) continue;
    taken[second.order[i]] = 1;
    child.order.push_back(second.order[i]);
    child.heading.push_back(second.heading[i]);
  }
  return child;
}

LengthedTour evolve(const DubinsCosts& c, const std::vector<std::vector<int>>& near, LengthedTour first,
                    const PopulationSettings& settings, std::mt19937_64& rng,
                    const std::function<void(LengthedTour&)>& improve, const std::function<bool()>& keep_going,
                    const std::function<bool()>& time_left) {
  std::vector<LengthedTour> members{std::move(first)};
  while (static_cast<int>(members.size()) < settings.members && keep_going()) {
    LengthedTour apart{members.front().tour, 0.0};
    for (int b = 0; b < settings.bridges_apart; ++b) double_bridge(apart.tour, rng);
    best_headings(c, apart.tour);
    local_search(c, near, apart.tour, time_left);
    apart.length_m = length(c, apart.tour);
    improve(apart);
    members.push_back(std::move(apart));
  }
  if (members.size() < 2) return members.front();
  const auto shorter = [](const LengthedTour& x, const LengthedTour& y) { return x.length_m < y.length_m; };
  double best_m = std::min_element(members.begin(), members.end(), shorter)->length_m;
  const int count = static_cast<int>(members.size());
  std::uniform_int_distribution<int> pick(0, count - 1), other(1, count - 1);  // the second parent: any other member
  for (long since_improved = 0; since_improved < settings.generations_in_a_row && keep_going(); ++since_improved) {
    const int a = pick(rng);
    const int b = (a + other(rng)) % count;
    const Tour& first_parent = members[a].tour;
    const Tour& second_parent = members[b].tour;
    LengthedTour child{order_crossover(first_parent, second_parent, rng), 0.0};
    local_search_around(c, near, child.tour,
                        weeds_at_new_edges(child.tour, first_parent, second_parent, c.headings()));
    child.length_m = length(c, child.tour);
    improve(child);
    const bool known = std::any_of(members.begin(), members.end(), [&](const LengthedTour& m) {
      return std::abs(m.length_m - child.length_m) < 1e-7;
    });
    auto longest = std::max_element(members.begin(), members.end(), shorter);
    if (known || child.length_m >= longest->length_m - 1e-9) continue;
    // The longest member goes, so the shortest stays unless the child is shorter still.
    if (child.length_m < best_m - 1e-9) {
      best_m = child.length_m;
      since_improved = -1;
    }
    *longest = std::move(child);
  }
  return *std::min_element(members.begin(), members.end(), shorter);
}

}  // namespace rumex::dtsp::detail
