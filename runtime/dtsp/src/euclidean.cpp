// The Euclidean TSP: a tour by 2-opt and Or-opt (the bound: held_karp.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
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

// Large fields: candidate lists: a move only ever joins a weed to one of its
// 10 nearest.
constexpr int kCandidates = 10;
constexpr int kExhaustiveUpTo = 250;
// Large fields' iterated search: a kick per this many weeds, its cuts at most
// kKickStretch places apart.
constexpr int kWeedsPerKick = 2;
constexpr int kKickStretch = 50;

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

// Local search driven by a queue of weeds ("don't-look bits"): a weed is
// tried as an end of 2-opt moves and of Or-opt runs, and a move queues the
// ends of the edges it changed. A kick of the iterated search below breaks
// three edges and makes three, so only the weeds around them are looked at again, where
// sweeps over every weed cost O(n m) per kick (at 10 000 weeds most of the
// planner's set-up).
class QueuedSearch {
 public:
  QueuedSearch(const std::vector<Weed>& w, const std::vector<std::vector<int>>& near, Cycle& t)
      : w_(w), near_(near), t_(t), queued_(w.size(), 0) {}

  void push(int weed) {
    if (!queued_[weed]) queued_[weed] = 1, queue_.push_back(weed);
  }
  void run() {
    while (!queue_.empty()) {
      const int a = queue_.front();
      queue_.pop_front();
      queued_[a] = 0;
      if (two_opt(a) || or_opt(a)) push(a);  // it may have more
    }
  }

 private:
  double d(int a, int b) const { return distance(w_[a], w_[b]); }
  int succ(int a) const { return t_.at(t_.pos[a] + 1); }
  int pred(int a) const { return t_.at(t_.pos[a] - 1); }

  // Edges (x1, x2) and (y1, y2), each x2 = succ(x1), y2 = succ(y1), become
  // (x1, y1) and (x2, y2): x2 .. y1 reversed.
  void apply_two_opt(int x1, int x2, int y1, int y2) {
    t_.reverse(t_.pos[x2], t_.pos[y1]);
    for (int e : {x1, x2, y1, y2}) push(e);
  }

  bool two_opt(int a) {
    const int n = t_.n();
    if (n < 5) return false;
    for (const bool forward : {true, false}) {
      const int b = forward ? succ(a) : pred(a);
      const double ab = d(a, b);
      for (int c : near_[a]) {
        const double ac = d(a, c);
        if (ac >= ab) break;
        // Forward: (a, b), (c, succ c) -> (a, c), (b, succ c). Backward:
        // (pred c, c), (b, a) -> (pred c, b), (c, a).
        const int e = forward ? succ(c) : pred(c);
        if (c == b || e == a) continue;
        if (ac + d(b, e) < ab + d(c, e) - 1e-12) {
          if (forward) apply_two_opt(a, b, c, e);
          else apply_two_opt(e, c, b, a);
          return true;
        }
      }
    }
    return false;
  }

  // Runs of 1 to 3 weeds holding a at either end, moved next to a weed near
  // one of its ends, either way round.
  bool or_opt(int a) {
    const int n = t_.n();
    for (int len = 1; len <= 3 && len + 3 <= n; ++len)
      for (const int i : {t_.pos[a], t_.pos[a] - len + 1}) {
        if (try_run(i, len)) return true;
        if (len == 1) break;  // both starts are a's position
      }
    return false;
  }

  bool try_run(int i, int len) {
    const int n = t_.n();
    const int first = t_.at(i), last = t_.at(i + len - 1), p = t_.at(i - 1), q = t_.at(i + len);
    const double removed = d(p, first) + d(last, q) - d(p, q);
    const int start = ((i % n) + n) % n;
    auto inside = [&](int weed) { return ((t_.pos[weed] - start) % n + n) % n < len; };
    for (int end : {first, last})
      for (int c : near_[end]) {
        if (inside(c)) continue;
        for (int side : {0, -1}) {  // the edge after c, then the edge before it
          const int x = t_.at(t_.pos[c] + side), y = t_.at(t_.pos[c] + side + 1);
          if (inside(x) || inside(y)) continue;
          const double base = d(x, y);
          const double forward = d(x, first) + d(last, y) - base;
          const double backward = d(x, last) + d(first, y) - base;
          if (std::min(forward, backward) < removed - 1e-12) {
            std::vector<int> run, rest;
            for (int k = 0; k < len; ++k) run.push_back(t_.at(start + k));
            for (int k = len; k < n; ++k) rest.push_back(t_.at(start + k));
            if (backward < forward) std::reverse(run.begin(), run.end());
            const auto after = std::find(rest.begin(), rest.end(), x) - rest.begin();
            rest.insert(rest.begin() + after + 1, run.begin(), run.end());
            t_.order = std::move(rest);
            t_.reindex();
            for (int e : {p, q, first, last, x, y}) push(e);
            return true;
          }
        }
      }
    return false;
  }

  const std::vector<Weed>& w_;
  const std::vector<std::vector<int>>& near_;
  Cycle& t_;
  std::vector<char> queued_;
  std::deque<int> queue_;
};

}  // namespace

EuclideanTour euclidean_tour(const std::vector<Weed>& weeds) {
  detail::check_field(weeds);
  std::vector<int> order = nearest_neighbour(weeds);
  const bool exhaustive = static_cast<int>(weeds.size()) <= kExhaustiveUpTo;
  const auto near = exhaustive ? std::vector<std::vector<int>>{} : detail::nearest_weeds(weeds, kCandidates);
  // Large fields: from every weed at first, then from the ends of a kick's
  // edges only.
  auto improve = [&](std::vector<int>& o, std::vector<int> around) {  // (a copy: `o` may be it)
    if (exhaustive) {
      while (two_opt_exhaustive(weeds, o) || or_opt_exhaustive(weeds, o)) {
      }
      return;
    }
    Cycle t(std::move(o));
    QueuedSearch search(weeds, near, t);
    for (int weed : around) search.push(weed);
    search.run();
    o = std::move(t.order);
  };
  improve(order, order);
  // Iterated local search: a double-bridge kick (which 2-opt cannot undo),
  // then local search again; keep the better tour. Fixed seed and round count,
  // so the tour depends on the field only.
  const int n = static_cast<int>(order.size());
  if (n >= 8) {
    std::mt19937_64 rng(12345);
    std::uniform_int_distribution<int> pick(1, n - 1);
    double best = closed_length(weeds, order);
    // Large fields: more kicks, each within a stretch of the tour (cuts a
    // whole tour apart join weeds far apart, which local search rarely
    // repairs into a shorter tour); each costs O(n) for the copy, not O(n m).
    const int rounds = exhaustive ? 100 : std::max(100, n / kWeedsPerKick);
    std::uniform_int_distribution<int> within(1, kKickStretch);
    for (int round = 0; round < rounds; ++round) {
      std::array<int, 3> cut{pick(rng), pick(rng), pick(rng)};
      if (!exhaustive) {
        cut[1] = std::min(n - 1, cut[0] + within(rng));
        cut[2] = std::min(n - 1, cut[1] + within(rng));
      }
      std::sort(cut.begin(), cut.end());
      if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
      std::vector<int> kicked(order.begin(), order.begin() + cut[0]);
      kicked.insert(kicked.end(), order.begin() + cut[1], order.begin() + cut[2]);
      kicked.insert(kicked.end(), order.begin() + cut[0], order.begin() + cut[1]);
      kicked.insert(kicked.end(), order.begin() + cut[2], order.end());
      std::vector<int> ends;  // of the three edges the kick broke, and so of the three it made
      for (int c : cut) ends.insert(ends.end(), {order[c - 1], order[c]});
      improve(kicked, ends);
      const double l = closed_length(weeds, kicked);
      if (l < best - 1e-12) best = l, order = std::move(kicked);
    }
  }
  // Start at weed 0, as every plan does, so tours compare position by position.
  std::rotate(order.begin(), std::find(order.begin(), order.end(), 0), order.end());
  return {order, closed_length(weeds, order)};
}

}  // namespace rumex::dtsp
