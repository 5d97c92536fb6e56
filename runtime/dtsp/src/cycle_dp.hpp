// Optimal headings for a fixed closed order: dynamic programming around the
// cycle, once per heading of the first position. O(n k^3) time, O(n k) memory.
#pragma once

#include <limits>
#include <vector>

namespace rumex::dtsp::detail {

// One step of both DPs: the best cost into each heading of position i from
// the costs at position i - 1 (cost becomes position i's; from[b] remembers
// the heading it came from).
template <class EdgeCost>
void advance(int i, int k, EdgeCost& edge_cost, std::vector<double>& cost, std::vector<double>& next,
             std::vector<int>& from) {
  for (int b = 0; b < k; ++b) {
    next[b] = std::numeric_limits<double>::infinity();
    for (int a = 0; a < k; ++a) {
      const double v = cost[a] + edge_cost(i - 1, a, b);
      if (v < next[b]) next[b] = v, from[b] = a;
    }
  }
  std::swap(cost, next);
}

// edge_cost(i, a, b): from position i with heading index a to position
// (i + 1) mod n with heading index b. Returns a heading index per position.
template <class EdgeCost>
std::vector<int> best_cycle_headings(int n, int k, EdgeCost&& edge_cost) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double best = kInf;
  std::vector<int> best_heading(n, 0);
  std::vector<std::vector<int>> from(n, std::vector<int>(k));
  std::vector<double> cost(k), next(k);
  for (int h0 = 0; h0 < k; ++h0) {
    std::fill(cost.begin(), cost.end(), kInf);
    cost[h0] = 0.0;
    for (int i = 1; i < n; ++i) advance(i, k, edge_cost, cost, next, from[i]);
    for (int b = 0; b < k; ++b) {
      const double v = cost[b] + edge_cost(n - 1, b, h0);
      if (v < best - 1e-12) {
        best = v;
        best_heading[n - 1] = b;
        for (int i = n - 1; i > 0; --i) best_heading[i - 1] = from[i][best_heading[i]];
        best_heading[0] = h0;
      }
    }
  }
  return best_heading;
}

// Optimal headings along an open path: start_cost(b) into position 0,
// edge_cost(i, a, b) from position i to i + 1, end_cost(a) out of position
// n - 1. O(n k^2).
template <class StartCost, class EdgeCost, class EndCost>
std::vector<int> best_path_headings(int n, int k, StartCost&& start_cost, EdgeCost&& edge_cost, EndCost&& end_cost) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<int>> from(n, std::vector<int>(k, 0));
  std::vector<double> cost(k), next(k);
  for (int b = 0; b < k; ++b) cost[b] = start_cost(b);
  for (int i = 1; i < n; ++i) advance(i, k, edge_cost, cost, next, from[i]);
  std::vector<int> heading(n, 0);
  double best = kInf;
  for (int b = 0; b < k; ++b)
    if (cost[b] + end_cost(b) < best) best = cost[b] + end_cost(b), heading[n - 1] = b;
  for (int i = n - 1; i > 0; --i) heading[i - 1] = from[i][heading[i]];
  return heading;
}

}  // namespace rumex::dtsp::detail
