// Double-bridge kicks searched where they cut.
#include "kicks.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "local_search.hpp"

namespace rumex::dtsp::detail {

std::vector<int> double_bridge(Tour& t, std::mt19937_64& rng) {
  const int n = t.size();
  if (n < 8) {
    std::uniform_int_distribution<int> pick(t.anchor < 0 ? 0 : 1, n - 1);  // an anchor stays at 0
    std::swap(t.order[pick(rng)], t.order[pick(rng)]);
    return {};
  }
  std::uniform_int_distribution<int> pick(1, n - 1);
  std::array<int, 3> cut{pick(rng), pick(rng), pick(rng)};
  std::sort(cut.begin(), cut.end());
  if (cut[0] == cut[1] || cut[1] == cut[2]) return {};
  Tour next;
  next.anchor = t.anchor;
  for (auto [from, to] : {std::pair{0, cut[0]}, {cut[1], cut[2]}, {cut[0], cut[1]}, {cut[2], n}}) {
    next.order.insert(next.order.end(), t.order.begin() + from, t.order.begin() + to);
    next.heading.insert(next.heading.end(), t.heading.begin() + from, t.heading.begin() + to);
  }
  t = next;
  const int c_end = cut[0] + cut[2] - cut[1];  // where B starts now
  std::vector<int> ends;
  for (int p : {cut[0], c_end, cut[2]}) ends.insert(ends.end(), {t.order[p - 1], t.order[p % n]});
  return ends;
}

bool kick_until_stuck(const DubinsCosts& c, const std::vector<std::vector<int>>& near, LengthedTour& best,
                      long in_a_row, std::mt19937_64& rng, const std::function<bool()>& before_kick,
                      const std::function<bool()>& time_left) {
  bool improved = false;
  for (long since_improved = 0; since_improved < in_a_row; ++since_improved) {
    if (!before_kick()) break;
    Tour candidate = best.tour;
    const std::vector<int> cut_ends = double_bridge(candidate, rng);
    // A tiny tour's swap, or two cuts at one place (one kick in 50 at 150
    // weeds): the local search of the whole tour.
    if (cut_ends.empty()) {
      best_headings(c, candidate);
      local_search(c, near, candidate, time_left);
    } else {
      local_search_around(c, near, candidate, cut_ends);
    }
    const double l = length(c, candidate);
    if (l < best.length_m - 1e-9) {
      best = {std::move(candidate), l};
      improved = true;
      since_improved = -1;
    }
  }
  return improved;
}

}  // namespace rumex::dtsp::detail
