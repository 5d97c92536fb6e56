#include "remove_reinsert.hpp"

#include <algorithm>
#include <limits>

#include "local_search.hpp"

namespace rumex::dtsp::detail {
namespace {

// Positions either side of a reinserted weed whose headings are re-chosen:
// the weed's best heading next to its old neighbours' headings is rarely the
// best once they may turn too.
constexpr int kHeadingMargin = 2;

// Takes out the weed at position i; returns the change of the tour's length.
double take_out(const DubinsCosts& c, Tour& t, int i) {
  const int p = t.previous(i), q = t.next(i);
  const double change = c(t.order[p], t.heading[p], t.order[q], t.heading[q]) - edge(c, t, p) - edge(c, t, i);
  t.order.erase(t.order.begin() + i);
  t.heading.erase(t.heading.begin() + i);
  return change;
}

struct Insertion {
  int after = -1;  // the new weed goes between this position and the next
  int heading = 0;
  double added = std::numeric_limits<double>::infinity();
};

// The cheapest place for `weed` on an edge touching one of its near weeds
// still in the tour (on any edge if none is).
Insertion cheapest_insertion(const DubinsCosts& c, const Tour& t, const std::vector<int>& pos,
                             const std::vector<char>& in_tour, const std::vector<int>& near_weeds, int weed) {
  Insertion best;
  auto consider = [&](int j) {
    const int jn = t.next(j);
    const double base = edge(c, t, j);
    // Cannot beat the best so far whatever the heading (with a margin over rounding).
    if (c.at_least(t.order[j], weed) + c.at_least(weed, t.order[jn]) - base >= best.added + 1e-9) return;
    for (int h = 0; h < c.headings(); ++h) {
      const double added =
          c(t.order[j], t.heading[j], weed, h) + c(weed, h, t.order[jn], t.heading[jn]) - base;
      if (added < best.added) best = {j, h, added};
    }
  };
  for (int v : near_weeds) {
    if (!in_tour[v]) continue;
    consider(t.previous(pos[v]));
    consider(pos[v]);
  }
  if (best.after < 0)
    for (int j = 0; j < t.size(); ++j) consider(j);
  return best;
}

// Takes the weed at a random position (never the anchor) and some of its
// nearest weeds: weeds that lie together but may be visited apart.
std::vector<int> pick_removal(const Tour& t, const std::vector<std::vector<int>>& near, int most,
                              std::mt19937_64& rng) {
  const int first = t.anchor < 0 ? 0 : 1;
  const int seed_weed = t.order[std::uniform_int_distribution<int>(first, t.size() - 1)(rng)];
  const int count = std::uniform_int_distribution<int>(1, std::min(most, t.size() - 3))(rng);
  std::vector<int> pool;
  for (int v : near[seed_weed])
    if (v != t.anchor) pool.push_back(v);
  // From the 2 count nearest, so that the same seed weed gives other sets.
  pool.resize(std::min<std::size_t>(pool.size(), 2 * static_cast<std::size_t>(count)));
  std::shuffle(pool.begin(), pool.end(), rng);
  pool.resize(std::min<std::size_t>(pool.size(), static_cast<std::size_t>(count - 1)));
  pool.push_back(seed_weed);
  return pool;
}

// One round; returns the change of the tour's length.
double one_round(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t, int most,
                 std::vector<char>& in_tour, std::mt19937_64& rng) {
  std::vector<int> removed = pick_removal(t, near, most, rng);
  double change = 0.0;
  for (int w : removed) {
    const int i = static_cast<int>(std::find(t.order.begin(), t.order.end(), w) - t.order.begin());
    change += take_out(c, t, i);
    in_tour[w] = 0;
  }
  std::shuffle(removed.begin(), removed.end(), rng);
  std::vector<int> pos(in_tour.size(), -1);
  for (int w : removed) {
    fill_positions(t, pos);
    const Insertion at = cheapest_insertion(c, t, pos, in_tour, near[w], w);
    t.order.insert(t.order.begin() + at.after + 1, w);
    t.heading.insert(t.heading.begin() + at.after + 1, at.heading);
    change += at.added;
    in_tour[w] = 1;
  }
  // Re-choose headings on the runs of positions within the margin of a
  // reinserted weed, each against fixed headings on both sides.
  const int n = t.size();
  fill_positions(t, pos);
  std::vector<char> marked(n, 0);
  for (int w : removed)
    for (int i = std::max(0, pos[w] - kHeadingMargin); i <= std::min(n - 1, pos[w] + kHeadingMargin); ++i)
      marked[i] = 1;
  for (int a = 0; a < n;) {
    if (!marked[a]) {
      ++a;
      continue;
    }
    int b = a;
    while (b + 1 < n && marked[b + 1]) ++b;
    if (b - a + 1 <= n - 2) change += rechoose_headings(c, t, a, b);
    a = b + 1;
  }
  return change;
}

}  // namespace

double remove_and_reinsert(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                           const RemovalSettings& settings, std::mt19937_64& rng) {
  double current = length(c, t);
  if (t.size() < 6) return current;
  std::vector<char> in_tour(t.order.size(), 0);
  for (int w : t.order) in_tour.at(w) = 1;
  // Threshold accepting: a round may lengthen the tour by up to a threshold
  // that falls linearly to zero over the rounds, so that the search can
  // climb out of the local optimum it starts in; the best tour seen is kept.
  const double start_threshold = settings.start_threshold_edges * current / t.size();
  Tour best = t, saved;
  double best_length = current;
  for (int round = 0; round < settings.rounds; ++round) {
    if (settings.keep_going && !settings.keep_going(best_length)) break;
    saved.order = t.order;
    saved.heading = t.heading;
    const double change = one_round(c, near, t, settings.most_removed, in_tour, rng);
    const double threshold = start_threshold * (1.0 - static_cast<double>(round) / settings.rounds);
    // Equal lengths are always kept: moving along a plateau lets later
    // rounds find the way down.
    if (change <= threshold + 1e-12) {
      current += change;
      if (current < best_length - 1e-9) {
        best_length = current;
        best.order = t.order;
        best.heading = t.heading;
      }
    } else {
      t.order.swap(saved.order);
      t.heading.swap(saved.heading);
    }
  }
  t = std::move(best);
  return length(c, t);
}

}  // namespace rumex::dtsp::detail
