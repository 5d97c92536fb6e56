// The generalized-TSP optimum by enumeration, for checking planners on a
// handful of weeds: every order and every heading index at every weed.
#pragma once

#include <algorithm>
#include <numbers>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::test {

// The optimum by enumeration: every order (with weed 0 first when
// fix_first: a closed tour has no first weed) and every heading index at
// every weed, measured by length(order, headings).
template <class Length>
double brute_force(const std::vector<dtsp::Weed>& w, int k, bool fix_first, Length&& length) {
  const int n = static_cast<int>(w.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  auto heading = [&](int h) { return 2.0 * std::numbers::pi * h / k; };
  double best = 1e300;
  do {
    std::vector<int> h(n, 0);
    for (;;) {
      std::vector<double> headings;
      for (int i = 0; i < n; ++i) headings.push_back(heading(h[i]));
      best = std::min(best, length(order, headings));
      int i = 0;
      while (i < n && ++h[i] == k) h[i++] = 0;
      if (i == n) break;
    }
  } while (std::next_permutation(order.begin() + (fix_first ? 1 : 0), order.end()));
  return best;
}

}  // namespace rumex::test
