// The Euclidean TSP: a tour by 2-opt and Or-opt, and the Held-Karp bound.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "field_checks.hpp"
#include "neighbours.hpp"
#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp {
namespace {

using detail::distance;

double closed_length(const std::vector<Weed>& w, const std::vector<int>& order) {
  double total = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) total += distance(w[order[i]], w[order[(i + 1) % order.size()]]);
  return total;
}

std::vector<int> nearest_neighbour(const std::vector<Weed>& w) {
  std::vector<int> order{0};
  std::vector<char> used(w.size(), 0);
  used[0] = 1;
  while (order.size() < w.size()) {
    // The first unused weed is taken before any comparison: a distance that
    // is infinite or NaN then still leaves a valid choice (comparing against
    // an infinite start value chose none and wrote used[-1]).
    int best = -1;
    double best_d = 0.0;
    for (int j = 0; j < static_cast<int>(w.size()); ++j) {
      if (used[j]) continue;
      const double d = distance(w[order.back()], w[j]);
      if (best < 0 || d < best_d) best = j, best_d = d;
    }
    used[best] = 1;
    order.push_back(best);
  }
  return order;
}

// Small fields: the whole neighbourhood, first improvement. Up to a few
// hundred weeds this is affordable and finds slightly better tours than
// candidate lists (measured on the benchmark fields).
// One improving 2-opt move, if any: reverse order[i+1..j].
bool two_opt_exhaustive(const std::vector<Weed>& w, std::vector<int>& o) {
  const int n = static_cast<int>(o.size());
  for (int i = 0; i < n - 1; ++i)
    for (int j = i + 2; j < n; ++j) {
      const int a = o[i], b = o[i + 1], c = o[j], d = o[(j + 1) % n];
      if (a == d) continue;
      if (distance(w[a], w[c]) + distance(w[b], w[d]) < distance(w[a], w[b]) + distance(w[c], w[d]) - 1e-12) {
        std::reverse(o.begin() + i + 1, o.begin() + j + 1);
        return true;
      }
    }
  return false;
}

// One improving Or-opt move: a run of 1 to 3 weeds moved elsewhere, either way round.
bool or_opt_exhaustive(const std::vector<Weed>& w, std::vector<int>& o) {
  const int n = static_cast<int>(o.size());
  for (int len = 1; len <= 3 && len < n - 1; ++len)
    for (int i = 0; i < n; ++i) {
      std::vector<int> run, rest;
      for (int k = 0; k < len; ++k) run.push_back(o[(i + k) % n]);
      for (int k = len; k < n; ++k) rest.push_back(o[(i + k) % n]);
      const double removed = distance(w[rest.back()], w[run.front()]) + distance(w[run.back()], w[rest.front()]) -
                             distance(w[rest.back()], w[rest.front()]);
      for (int j = 0; j + 1 < static_cast<int>(rest.size()); ++j) {
        const Weed& p = w[rest[j]];
        const Weed& q = w[rest[j + 1]];
        const double base = distance(p, q);
        const double forward = distance(p, w[run.front()]) + distance(w[run.back()], q) - base;
        const double backward = distance(p, w[run.back()]) + distance(w[run.front()], q) - base;
        if (std::min(forward, backward) < removed - 1e-12) {
          if (backward < forward) std::reverse(run.begin(), run.end());
          rest.insert(rest.begin() + j + 1, run.begin(), run.end());
          o = rest;
          return true;
        }
      }
    }
  return false;
}

// Large fields: candidate lists.
// Candidate lists: a move only ever joins a weed to one of its 10 nearest.
constexpr int kCandidates = 10;
constexpr int kExhaustiveUpTo = 250;

// An order with its inverse, kept in step.
struct Cycle {
  std::vector<int> order, pos;
  explicit Cycle(std::vector<int> o) : order(std::move(o)), pos(order.size()) { reindex(); }
  int n() const { return static_cast<int>(order.size()); }
  int at(int i) const { return order[((i % n()) + n()) % n()]; }
  void reindex() {
    for (int i = 0; i < n(); ++i) pos[order[i]] = i;
  }
  // Reverses positions from..to going forward around the cycle (the shorter
  // side: reversing the complement gives the same cycle).
  void reverse(int from, int to) {
    int length = ((to - from) % n() + n()) % n() + 1;
    if (2 * length > n()) {
      const int f = to + 1;
      to = from - 1, from = f, length = n() - length;
    }
    for (int k = 0; k < length / 2; ++k) {
      const int a = ((from + k) % n() + n()) % n(), b = ((to - k) % n() + n()) % n();
      std::swap(order[a], order[b]);
      pos[order[a]] = a, pos[order[b]] = b;
    }
  }
};

// One sweep of 2-opt moves: replace edges (a, b) and (c, d) by (a, c) and
// (b, d) for c near a and closer to it than b.
bool two_opt(const std::vector<Weed>& w, const std::vector<std::vector<int>>& near, Cycle& t) {
  bool improved = false;
  const int n = t.n();
  for (int i = 0; i < n; ++i) {
    for (bool moved = true; moved;) {
      moved = false;
      const int a = t.at(i), b = t.at(i + 1);
      const double ab = distance(w[a], w[b]);
      for (int c : near[a]) {
        const double ac = distance(w[a], w[c]);
        if (ac >= ab) break;
        const int j = t.pos[c], d = t.at(j + 1);
        if (c == b || d == a) continue;
        if (ac + distance(w[b], w[d]) < ab + distance(w[c], w[d]) - 1e-12) {
          t.reverse(i + 1, j);
          moved = improved = true;
          break;
        }
      }
    }
  }
  return improved;
}

// One sweep of Or-opt moves: a run of 1 to 3 weeds moved next to a weed near
// one of its ends, either way round.
bool or_opt(const std::vector<Weed>& w, const std::vector<std::vector<int>>& near, Cycle& t) {
  bool improved = false;
  const int n = t.n();
  for (int len = 1; len <= 3 && len + 3 <= n; ++len) {
    for (int i = 0; i < n; ++i) {
      const int first = t.at(i), last = t.at(i + len - 1), p = t.at(i - 1), q = t.at(i + len);
      const double removed = distance(w[p], w[first]) + distance(w[last], w[q]) - distance(w[p], w[q]);
      auto inside = [&](int weed) { return ((t.pos[weed] - i) % n + n) % n < len; };
      bool moved = false;
      for (int end : {first, last}) {
        for (int c : near[end]) {
          if (inside(c)) continue;
          for (int side : {0, -1}) {  // the edge after c, then the edge before it
            const int x = t.at(t.pos[c] + side), y = t.at(t.pos[c] + side + 1);
            if (inside(x) || inside(y)) continue;
            const double base = distance(w[x], w[y]);
            const double forward = distance(w[x], w[first]) + distance(w[last], w[y]) - base;
            const double backward = distance(w[x], w[last]) + distance(w[first], w[y]) - base;
            if (std::min(forward, backward) < removed - 1e-12) {
              std::vector<int> run, rest;
              for (int k = 0; k < len; ++k) run.push_back(t.at(i + k));
              for (int k = len; k < n; ++k) rest.push_back(t.at(i + k));
              if (backward < forward) std::reverse(run.begin(), run.end());
              const auto after = std::find(rest.begin(), rest.end(), x) - rest.begin();
              rest.insert(rest.begin() + after + 1, run.begin(), run.end());
              t.order = std::move(rest);
              t.reindex();
              moved = improved = true;
              break;
            }
          }
          if (moved) break;
        }
        if (moved) break;
      }
    }
  }
  return improved;
}

}  // namespace

EuclideanTour euclidean_tour(const std::vector<Weed>& weeds) {
  detail::check_field(weeds);
  std::vector<int> order = nearest_neighbour(weeds);
  const bool exhaustive = static_cast<int>(weeds.size()) <= kExhaustiveUpTo;
  const auto near = exhaustive ? std::vector<std::vector<int>>{} : detail::nearest_weeds(weeds, kCandidates);
  auto improve = [&](std::vector<int>& o) {
    if (exhaustive) {
      while (two_opt_exhaustive(weeds, o) || or_opt_exhaustive(weeds, o)) {
      }
      return;
    }
    Cycle t(std::move(o));
    while (two_opt(weeds, near, t) || or_opt(weeds, near, t)) {
    }
    o = std::move(t.order);
  };
  improve(order);
  // Iterated local search: a double-bridge kick (which 2-opt cannot undo),
  // then local search again; keep the better tour. Fixed seed and round count,
  // so the tour depends on the field only.
  const int n = static_cast<int>(order.size());
  if (n >= 8) {
    std::mt19937_64 rng(12345);
    std::uniform_int_distribution<int> pick(1, n - 1);
    double best = closed_length(weeds, order);
    for (int round = 0; round < 100; ++round) {
      std::array<int, 3> cut{pick(rng), pick(rng), pick(rng)};
      std::sort(cut.begin(), cut.end());
      if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
      std::vector<int> kicked(order.begin(), order.begin() + cut[0]);
      kicked.insert(kicked.end(), order.begin() + cut[1], order.begin() + cut[2]);
      kicked.insert(kicked.end(), order.begin() + cut[0], order.begin() + cut[1]);
      kicked.insert(kicked.end(), order.begin() + cut[2], order.end());
      improve(kicked);
      const double l = closed_length(weeds, kicked);
      if (l < best - 1e-12) best = l, order = std::move(kicked);
    }
  }
  // Start at weed 0, as every plan does, so tours compare position by position.
  std::rotate(order.begin(), std::find(order.begin(), order.end(), 0), order.end());
  return {order, closed_length(weeds, order)};
}

double held_karp_bound(const std::vector<Weed>& weeds, int iterations, std::optional<double> tour_length_m) {
  detail::check_field(weeds);
  const int n = static_cast<int>(weeds.size());
  if (n == 2) return 2.0 * distance(weeds[0], weeds[1]);
  if (tour_length_m && !(*tour_length_m > 0.0 && std::isfinite(*tour_length_m)))
    throw std::invalid_argument("held_karp_bound: a tour length must be a positive number of metres");
  const double upper = tour_length_m ? *tour_length_m : euclidean_tour(weeds).length_m;
  std::vector<double> pi(n, 0.0);
  std::vector<int> degree(n);
  double best = 0.0, step_scale = 2.0;
  int since_improvement = 0;
  auto cost = [&](int i, int j) { return distance(weeds[i], weeds[j]) + pi[i] + pi[j]; };
  std::vector<double> key(n);
  std::vector<int> parent(n), outside;
  for (int it = 0; it < iterations; ++it) {
    // Minimum spanning tree on 1..n-1 (Prim), plus the two cheapest edges at 0.
    // The vertices not yet in the tree are kept in one array (swap-removed),
    // and one pass over them both relaxes their keys and picks the next vertex:
    // half the work of scanning all n twice per vertex, and the same tree, since
    // ties go to the smallest index as in that plain form.
    std::fill(degree.begin(), degree.end(), 0);
    std::fill(key.begin(), key.end(), std::numeric_limits<double>::infinity());
    std::fill(parent.begin(), parent.end(), -1);
    outside.resize(n - 2);
    std::iota(outside.begin(), outside.end(), 2);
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
    int first = -1, second = -1;
    for (int v = 1; v < n; ++v) {
      if (first < 0 || cost(0, v) < cost(0, first)) second = first, first = v;
      else if (second < 0 || cost(0, v) < cost(0, second)) second = v;
    }
    tree += cost(0, first) + cost(0, second);
    degree[0] = 2;
    ++degree[first];
    ++degree[second];
    const double bound = tree - 2.0 * std::accumulate(pi.begin(), pi.end(), 0.0);
    if (bound > best + 1e-12) {
      best = bound;
      since_improvement = 0;
    } else if (++since_improvement >= 20) {
      step_scale /= 2.0;
      since_improvement = 0;
    }
    double norm = 0.0;
    for (int v = 0; v < n; ++v) norm += (degree[v] - 2.0) * (degree[v] - 2.0);
    if (norm == 0.0) break;  // the 1-tree is a tour: the bound is exact
    const double step = step_scale * (upper - bound) / norm;
    for (int v = 0; v < n; ++v) pi[v] += step * (degree[v] - 2.0);
  }
  return best;
}

}  // namespace rumex::dtsp
