// The Held-Karp 1-tree bound of the Euclidean instance, by subgradient ascent
// on node penalties pi: for any pi, the cheapest 1-tree under the costs
// d(i, j) + pi_i + pi_j, less 2 sum(pi), is no longer than any closed tour.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "field_checks.hpp"
#include "held_karp.hpp"
#include "neighbours.hpp"
#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp {
namespace {

using detail::distance;

// Beyond this many weeds the ascent runs on candidate edges (below); up to
// it every 1-tree is exact, as it always was (the benchmark tables' bounds).
// On 1500-weed fields both ascents end within 0.2 % of each other (a test).
constexpr int kAllEdgesUpTo = 1000;
// Candidate edges per weed for the ascent on large fields.
constexpr int kAscentNeighbours = 10;
// Steps of that ascent between exact 1-trees.
constexpr int kExactEvery = 10;

// A tree on weeds 1..n-1 of cost `tree` made a 1-tree: weed 0 joined by its
// two cheapest edges of all. Returns the 1-tree's bound value.
double with_weed_zero(const std::vector<Weed>& weeds, const std::vector<double>& pi, double tree,
                      std::vector<int>& degree) {
  const int n = static_cast<int>(weeds.size());
  auto cost = [&](int i, int j) { return distance(weeds[i], weeds[j]) + pi[i] + pi[j]; };
  int first = -1, second = -1;
  for (int v = 1; v < n; ++v) {
    if (first < 0 || cost(0, v) < cost(0, first)) second = first, first = v;
    else if (second < 0 || cost(0, v) < cost(0, second)) second = v;
  }
  tree += cost(0, first) + cost(0, second);
  degree[0] = 2;
  ++degree[first];
  ++degree[second];
  return tree - 2.0 * std::accumulate(pi.begin(), pi.end(), 0.0);
}

// The cheapest 1-tree over all n^2 edges (Prim on 1..n-1, plus the two
// cheapest edges at 0); fills degree, and parent when given. O(n^2).
double dense_one_tree(const std::vector<Weed>& weeds, const std::vector<double>& pi, std::vector<int>& degree,
                      std::vector<int>* parent_out = nullptr) {
  const int n = static_cast<int>(weeds.size());
  auto cost = [&](int i, int j) { return distance(weeds[i], weeds[j]) + pi[i] + pi[j]; };
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1), outside(n - 2);
  std::fill(degree.begin(), degree.end(), 0);
  std::iota(outside.begin(), outside.end(), 2);
  // The vertices not yet in the tree are kept in one array (swap-removed),
  // and one pass over them both relaxes their keys and picks the next vertex:
  // half the work of scanning all n twice per vertex, and the same tree, since
  // ties go to the smallest index as in that plain form.
  double tree = 0.0;
  for (int u = 1;;) {
    if (parent[u] >= 0) {
      tree += cost(u, parent[u]);
      ++degree[u];
      ++degree[parent[u]];
    }
    if (outside.empty()) break;
    std::size_t next = 0;
    const Weed& at = weeds[u];
    for (std::size_t k = 0; k < outside.size(); ++k) {
      const int v = outside[k];
      // The square root only where the edge can beat the key: the test on
      // squares lets through everything the exact test below accepts
      // (with a nanometre to spare for rounding), and most edges fail it.
      const double room = key[v] - pi[u] - pi[v] + 1e-9;
      const double dx = at.x_m - weeds[v].x_m, dy = at.y_m - weeds[v].y_m;
      if (room > 0.0 && dx * dx + dy * dy < room * room) {
        const double c = cost(u, v);
        if (c < key[v]) key[v] = c, parent[v] = u;
      }
      const int w = outside[next];
      if (key[v] < key[w] || (key[v] == key[w] && v < w)) next = k;
    }
    u = outside[next];
    outside[next] = outside.back();
    outside.pop_back();
  }
  if (parent_out) *parent_out = std::move(parent);
  return with_weed_zero(weeds, pi, tree, degree);
}

// Adds the edges of a tree given by its parents to `graph`, both ways.
void add_tree_edges(const std::vector<int>& parent, std::vector<std::vector<int>>& graph) {
  const auto add = [&](int a, int b) {
    auto& edges = graph[a];
    const auto at = std::lower_bound(edges.begin(), edges.end(), b);
    if (at == edges.end() || *at != b) edges.insert(at, b);
  };
  for (int v = 0; v < static_cast<int>(parent.size()); ++v)
    if (parent[v] >= 0) add(v, parent[v]), add(parent[v], v);
}

// The weeds' nearest neighbours both ways, and the edges of the minimum
// spanning tree of weeds 1..n-1 (dense_one_tree's parents at pi = 0), which
// keep the graph connected where neighbour lists alone leave patches apart.
std::vector<std::vector<int>> candidate_graph(const std::vector<Weed>& weeds, const std::vector<int>& mst_parent) {
  std::vector<std::vector<int>> graph = detail::nearest_weeds(weeds, kAscentNeighbours);
  const int n = static_cast<int>(weeds.size());
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < kAscentNeighbours && i < static_cast<int>(graph[a].size()); ++i) graph[graph[a][i]].push_back(a);
  for (auto& edges : graph) {
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  }
  add_tree_edges(mst_parent, graph);
  return graph;
}

// The cheapest 1-tree using only `graph`'s edges on 1..n-1 (lazy Prim on a
// heap, O(E log n)) and the two cheapest edges of all at 0. Its value can
// exceed the true cheapest 1-tree's, so it steers the ascent but is not the
// bound; its degrees are the ascent's subgradient. `graph` holds a spanning
// tree of 1..n-1 (candidate_graph), so the tree always spans.
double sparse_one_tree(const std::vector<Weed>& weeds, const std::vector<std::vector<int>>& graph,
                       const std::vector<double>& pi, std::vector<int>& degree) {
  const int n = static_cast<int>(weeds.size());
  auto cost = [&](int i, int j) { return distance(weeds[i], weeds[j]) + pi[i] + pi[j]; };
  std::fill(degree.begin(), degree.end(), 0);
  std::vector<char> in_tree(n, 0);
  using Edge = std::pair<double, std::pair<int, int>>;  // cost, (to, from)
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> heap;
  double tree = 0.0;
  int joined = 0;
  auto join = [&](int u) {
    in_tree[u] = 1;
    ++joined;
    for (int v : graph[u])
      if (v != 0 && !in_tree[v]) heap.push({cost(u, v), {v, u}});
  };
  join(1);
  while (joined < n - 1) {
    if (heap.empty()) throw std::logic_error("held_karp_bound: the candidate graph does not span the weeds");
    const auto [c, edge] = heap.top();
    heap.pop();
    const auto [v, u] = edge;
    if (in_tree[v]) continue;
    tree += c;
    ++degree[u];
    ++degree[v];
    join(v);
  }
  return with_weed_zero(weeds, pi, tree, degree);
}

}  // namespace

double held_karp_bound(const std::vector<Weed>& weeds, int iterations, std::optional<double> tour_length_m,
                       std::optional<std::chrono::steady_clock::time_point> deadline) {
  detail::check_field(weeds);
  const int n = static_cast<int>(weeds.size());
  if (n == 2) return 2.0 * distance(weeds[0], weeds[1]);
  if (tour_length_m && !(*tour_length_m > 0.0 && std::isfinite(*tour_length_m)))
    throw std::invalid_argument("held_karp_bound: a tour length must be a positive number of metres");
  const double upper = tour_length_m ? *tour_length_m : euclidean_tour(weeds).length_m;
  return detail::held_karp_ascent(weeds, iterations, upper, deadline,
                                  n > kAllEdgesUpTo ? detail::Ascent::kCandidateEdges : detail::Ascent::kAllEdges);
}

namespace detail {

double held_karp_ascent(const std::vector<Weed>& weeds, int iterations, double upper,
                        std::optional<std::chrono::steady_clock::time_point> deadline, Ascent ascent) {
  const int n = static_cast<int>(weeds.size());
  std::vector<double> pi(n, 0.0);
  std::vector<int> degree(n);

  // Large fields: the ascent on candidate edges, O(n log n) a step instead
  // of O(n^2); then one exact 1-tree at the best penalties found, which is
  // the bound (valid for any penalties).
  const bool sparse = ascent == Ascent::kCandidateEdges;
  std::vector<std::vector<int>> graph;
  double best = 0.0;
  if (sparse) {
    std::vector<int> mst_parent;
    best = dense_one_tree(weeds, pi, degree, &mst_parent);  // pi = 0: a bound already
    graph = candidate_graph(weeds, mst_parent);
  }
  std::vector<double> best_pi = pi, last_exact_pi = pi;
  double best_steer = -std::numeric_limits<double>::infinity(), step_scale = 2.0;
  int since_improvement = 0;
  std::vector<int> parent;
  for (int it = 0; it < iterations; ++it) {
    // (The first 1-tree always: at pi = 0 it is the minimum spanning tree's bound.)
    if (it > 0 && deadline && std::chrono::steady_clock::now() > *deadline) break;
    // On candidate edges, the exact 1-tree now and then: a bound at these
    // penalties, its degrees for this step, and the edges it uses that the
    // candidates lack (a weed the ascent made cheap draws edges from afar),
    // added so the ascent sees them from now on. (Step 0's is the one made
    // above with the graph.)
    const bool exact = !sparse || it % kExactEvery == 0;
    const double value = sparse && it == 0 ? best
                         : exact           ? dense_one_tree(weeds, pi, degree, sparse ? &parent : nullptr)
                                           : sparse_one_tree(weeds, graph, pi, degree);
    if (sparse && exact) last_exact_pi = pi;
    if (sparse && exact && it > 0) {
      best = std::max(best, value);
      add_tree_edges(parent, graph);
    }
    if (value > best_steer + 1e-12) {
      best_steer = value;
      best_pi = pi;
      since_improvement = 0;
    } else if (++since_improvement >= 20) {
      step_scale /= 2.0;
      since_improvement = 0;
    }
    double norm = 0.0;
    for (int v = 0; v < n; ++v) norm += (degree[v] - 2.0) * (degree[v] - 2.0);
    if (norm == 0.0) break;  // the 1-tree is a tour: the bound is exact
    const double step = step_scale * (upper - value) / norm;
    for (int v = 0; v < n; ++v) pi[v] += step * (degree[v] - 2.0);
  }
  if (!sparse) return std::max(best_steer, 0.0);
  // The best penalties' exact 1-tree, unless it was one of those above or
  // the clock has run out (best is a bound already).
  if (best_pi == last_exact_pi || (deadline && std::chrono::steady_clock::now() > *deadline)) return best;
  return std::max(best, dense_one_tree(weeds, best_pi, degree));
}

}  // namespace detail
}  // namespace rumex::dtsp
