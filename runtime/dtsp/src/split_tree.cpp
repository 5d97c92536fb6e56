// The 1-tree under split costs, by Prim over all pairs of weeds.
#include "split_tree.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "field_checks.hpp"

namespace rumex::dtsp::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Pairs pairs_of(const Lengths& l) {
  Pairs p;
  p.id.assign(l.slots(), -1);
  for (int i = 0; i < l.n; ++i)
    for (int c = l.first[i]; c < l.first[i + 1]; ++c) {
      const int j = l.other[c];
      if (i > j) continue;
      p.id[c] = p.count++;
      p.line_m.push_back(l.line_m[c]);
      for (int d = l.first[j]; d < l.first[j + 1]; ++d)
        if (l.other[d] == i) p.id[d] = p.id[c];
    }
  return p;
}

namespace {

// Prim's minimum spanning tree over the weeds from `first` on, and with
// `start` the open path's start as node n too (its edges theta0 E), under
// c1 + pi_u + pi_v: its cost (penalties included), with degree and
// pair_used counted. O(n^2): each added weed's slots are stamped, so one
// pass over the rest prices its candidate pairs by their share and the
// others by theta0 E.
double spanning_tree(const std::vector<Weed>& weeds, const Lengths& l, const Pairs& pairs,
                     const std::vector<double>& share, double theta0, const std::vector<double>& pi,
                     const std::optional<Weed>& start, int first, std::vector<int>& degree,
                     std::vector<char>& pair_used) {
  const int n = static_cast<int>(weeds.size());
  const int nodes = start ? n + 1 : n;
  const auto at = [&](int v) -> const Weed& { return v == n ? *start : weeds[v]; };
  std::vector<double> key(nodes, kInf);
  std::vector<int> parent(nodes, -1), parent_pair(nodes, -1), stamp(nodes, -1);
  std::vector<char> in_tree(nodes, 0);
  double total = 0.0;
  int u = first;
  key[u] = 0.0;
  for (int added = first; added < nodes; ++added) {
    in_tree[u] = 1;
    if (parent[u] >= 0) {
      total += key[u];
      ++degree[u], ++degree[parent[u]];
      if (parent_pair[u] >= 0) pair_used[parent_pair[u]] = 1;
    }
    if (u < n)
      for (int slot = l.first[u]; slot < l.first[u + 1]; ++slot) {
        const int v = l.other[slot], pid = pairs.id[slot];
        stamp[v] = u;
        if (v < first || in_tree[v]) continue;
        const double c = share[pid] + pi[u] + pi[v];
        if (c < key[v]) key[v] = c, parent[v] = u, parent_pair[v] = pid;
      }
    int next = -1;
    for (int v = first; v < nodes; ++v) {
      if (in_tree[v]) continue;
      if (stamp[v] != u) {
        const double c = theta0 * distance(at(u), at(v)) + pi[u] + pi[v];
        if (c < key[v]) key[v] = c, parent[v] = u, parent_pair[v] = -1;
      }
      if (next < 0 || key[v] < key[next]) next = v;
    }
    if (next < 0) break;
    u = next;
  }
  return total;
}

double less_twice(double total, const std::vector<double>& pi) {
  for (double p : pi) total -= 2.0 * p;
  return total;
}

}  // namespace

double split_one_tree(const std::vector<Weed>& weeds, const Lengths& l, const Pairs& pairs, const std::vector<double>& share,
                      double theta0, const std::vector<double>& pi, std::vector<int>& degree,
                      std::vector<char>& pair_used) {
  const int n = static_cast<int>(weeds.size());
  std::fill(degree.begin(), degree.end(), 0);
  std::fill(pair_used.begin(), pair_used.end(), 0);
  double total = spanning_tree(weeds, l, pairs, share, theta0, pi, std::nullopt, 1, degree, pair_used);
  // Weed 0's two cheapest edges.
  std::vector<double> to_zero(n, kInf);
  std::vector<int> zero_pair(n, -1);
  for (int v = 1; v < n; ++v) to_zero[v] = theta0 * distance(weeds[0], weeds[v]) + pi[0] + pi[v];
  for (int c = l.first[0]; c < l.first[1]; ++c) {
    const int v = l.other[c];
    to_zero[v] = share[pairs.id[c]] + pi[0] + pi[v], zero_pair[v] = pairs.id[c];
  }
  int first = -1, second = -1;
  for (int v = 1; v < n; ++v) {
    if (first < 0 || to_zero[v] < to_zero[first]) second = first, first = v;
    else if (second < 0 || to_zero[v] < to_zero[second]) second = v;
  }
  for (const int v : {first, second}) {
    if (v < 0) continue;
    total += to_zero[v];
    ++degree[0], ++degree[v];
    if (zero_pair[v] >= 0) pair_used[zero_pair[v]] = 1;
  }
  if (n == 2) total += to_zero[1], ++degree[0], ++degree[1];  // the tour there and back
  return less_twice(total, pi);
}

double split_open_tree(const std::vector<Weed>& weeds, const Lengths& l, const Pairs& pairs,
                       const std::vector<double>& share, double theta0, const std::vector<double>& pi,
                       const OpenEnds& ends, std::vector<int>& degree, std::vector<char>& pair_used) {
  const int n = static_cast<int>(weeds.size());
  std::fill(degree.begin(), degree.end(), 0);
  std::fill(pair_used.begin(), pair_used.end(), 0);
  const Weed start{ends.start.x_m, ends.start.y_m};
  double total = spanning_tree(weeds, l, pairs, share, theta0, pi, start, 0, degree, pair_used);
  // The end: its edge back to the start (no length; the start's second
  // edge), and its cheapest edge from a weed (theta0 E to the end pose, or
  // nothing without one).
  int last = 0;
  double last_cost = kInf;
  for (int v = 0; v < n; ++v) {
    const double c = (ends.end ? theta0 * distance(weeds[v], {ends.end->x_m, ends.end->y_m}) : 0.0) + pi[v];
    if (c < last_cost) last_cost = c, last = v;
  }
  total += pi[n] + last_cost;
  ++degree[n], ++degree[last];
  return less_twice(total, pi);
}

}  // namespace rumex::dtsp::detail
