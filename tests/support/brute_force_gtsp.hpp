// The generalized-TSP optimum by enumeration, for checking planners on a
// handful of weeds: every order and every heading index at every weed.
#pragma once

#include <algorithm>
#include <numbers>
#include <optional>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"

namespace rumex::test {

// The least cost(order, heading_indices) over every order of n weeds (with
// weed 0 first when fix_first: a closed tour has no first weed) and every
// heading index 0..k-1 at every weed.
template <class Cost>
double brute_force_indices(int n, int k, bool fix_first, Cost&& cost) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  double best = 1e300;
  do {
    std::vector<int> h(n, 0);
    for (;;) {
      best = std::min(best, cost(order, h));
      int i = 0;
      while (i < n && ++h[i] == k) h[i++] = 0;
      if (i == n) break;
    }
  } while (std::next_permutation(order.begin() + (fix_first ? 1 : 0), order.end()));
  return best;
}

// The Dubins optimum by enumeration: the closed tour through w, or with
// `ends` the open path from ends.start through w (to ends.end if it has
// one), headings 2 pi h / k. Every (weed, heading) to (weed, heading) length
// is dubins::shortest_path's, computed once into a table, and a candidate's
// length is the sum of its edges in the order dubins_tour_length and
// dubins_path_length add them, so the optimum is theirs to the bit; the
// table only spares recomputing each edge for every one of the k^n heading
// choices (which made these tests minutes long under AddressSanitizer).
inline double brute_force_dubins(const std::vector<dtsp::Weed>& w, int k, double rho,
                                 const std::optional<dtsp::OpenEnds>& ends = std::nullopt) {
  const int n = static_cast<int>(w.size()), nodes = n * k;
  auto pose = [&](int node) {
    const dtsp::Weed& weed = w[node / k];
    return dubins::Pose{weed.x_m, weed.y_m, 2.0 * std::numbers::pi * (node % k) / k};
  };
  std::vector<double> edge(static_cast<std::size_t>(nodes) * nodes), lead_in(nodes), lead_out(nodes);
  for (int a = 0; a < nodes; ++a) {
    for (int b = 0; b < nodes; ++b)
      if (a / k != b / k) edge[a * nodes + b] = dubins::shortest_path(pose(a), pose(b), rho).length_m();
    if (ends) lead_in[a] = dubins::shortest_path(ends->start, pose(a), rho).length_m();
    if (ends && ends->end) lead_out[a] = dubins::shortest_path(pose(a), *ends->end, rho).length_m();
  }
  return brute_force_indices(n, k, !ends, [&](const std::vector<int>& order, const std::vector<int>& h) {
    auto node = [&](int i) { return order[i] * k + h[i]; };
    if (!ends) {
      double total = 0.0;
      for (int i = 0; i < n; ++i) total += edge[node(i) * nodes + node((i + 1) % n)];
      return total;
    }
    double total = lead_in[node(0)];
    for (int i = 0; i + 1 < n; ++i) total += edge[node(i) * nodes + node(i + 1)];
    if (ends->end) total += lead_out[node(n - 1)];
    return total;
  });
}

}  // namespace rumex::test
