#include "local_search.hpp"

#include <algorithm>

#include "cycle_dp.hpp"

namespace rumex::dtsp::detail {

// Optimal headings for a fixed order. The cycle DP reads each edge's K^2
// lengths K times: they are looked up once, into a table.
void best_headings(const DubinsCosts& c, Tour& t) {
  const int n = static_cast<int>(t.order.size()), k = c.headings();
  std::vector<double> edge(static_cast<std::size_t>(n) * k * k);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) edge[(static_cast<std::size_t>(i) * k + a) * k + b] = c(t.order[i], a, t.order[(i + 1) % n], b);
  t.heading = detail::best_cycle_headings(
      n, k, [&](int i, int a, int b) { return edge[(static_cast<std::size_t>(i) * k + a) * k + b]; });
}

// Moves the weed at position i next to one of its near weeds, with its best
// heading there, at the first place (in near order) where that shortens the
// tour; refills pos after a move.
bool relocate_at(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t, std::vector<int>& pos,
                 int i) {
  const int n = t.size(), k = c.headings();
  if (t.order[i] == t.anchor) return false;  // an open path's start stays first
  const int p = (i + n - 1) % n, q = (i + 1) % n;
  const double gain = c(t.order[p], t.heading[p], t.order[i], t.heading[i]) +
                      c(t.order[i], t.heading[i], t.order[q], t.heading[q]) -
                      c(t.order[p], t.heading[p], t.order[q], t.heading[q]);
  for (int v : near[t.order[i]]) {
    for (int j : {(pos[v] + n - 1) % n, pos[v]}) {  // the edges before and after v
      const int jn = (j + 1) % n;
      if (j == i || jn == i || j == p) continue;  // j == p: the same place
      const double base = c(t.order[j], t.heading[j], t.order[jn], t.heading[jn]);
      // Cannot pay off whatever the heading (a margin over rounding in the lengths).
      if (c.at_least(t.order[j], t.order[i]) + c.at_least(t.order[i], t.order[jn]) - base >= gain) continue;
      for (int h = 0; h < k; ++h) {
        const double added =
            c(t.order[j], t.heading[j], t.order[i], h) + c(t.order[i], h, t.order[jn], t.heading[jn]) - base;
        if (added < gain - 1e-9) {
          const int weed = t.order[i];
          t.order.erase(t.order.begin() + i);
          t.heading.erase(t.heading.begin() + i);
          const int at = (j < i ? j : j - 1) + 1;
          t.order.insert(t.order.begin() + at, weed);
          t.heading.insert(t.heading.begin() + at, h);
          fill_positions(t, pos);
          return true;
        }
      }
    }
  }
  return false;
}

// Moves weeds next to one of their near weeds wherever that shortens the
// tour: one sweep over the tour, applying every improving move as it is found
// (a scan that restarts after each move costs O(n) scans, which is what kept
// thousands of weeds out of reach).
bool relocate(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t) {
  const int n = static_cast<int>(t.order.size());
  if (n < 4) return false;
  std::vector<int> pos = positions(t);
  bool improved = false;
  for (int i = 0; i < n; ++i) improved = relocate_at(c, near, t, pos, i) || improved;
  return improved;
}

// 2-opt with headings: reversing a stretch and turning its headings by pi
// keeps every inner edge's length (D(a, b) = D(b + pi, a + pi)), so only the
// two boundary edges change. Needs K even, so that pi is a candidate turn.
// The new edge joins the weed at i to one of its near weeds after it, the
// first (in near order) that shortens the tour; returns the far end of the
// reversed stretch, or -1.
int reverse_after(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t, std::vector<int>& pos,
                  int i) {
  const int n = t.size(), k = c.headings();
  auto flip = [&](int h) { return (h + k / 2) % k; };
  for (int v : near[t.order[i]]) {
    const int j = pos[v];
    if (j < i + 2) continue;
    const int jn = (j + 1) % n;
    if (jn == i) continue;
    const double before = c(t.order[i], t.heading[i], t.order[i + 1], t.heading[i + 1]) +
                          c(t.order[j], t.heading[j], t.order[jn], t.heading[jn]);
    const double after = c(t.order[i], t.heading[i], t.order[j], flip(t.heading[j])) +
                         c(t.order[i + 1], flip(t.heading[i + 1]), t.order[jn], t.heading[jn]);
    if (after < before - 1e-9) {
      std::reverse(t.order.begin() + i + 1, t.order.begin() + j + 1);
      std::reverse(t.heading.begin() + i + 1, t.heading.begin() + j + 1);
      for (int m = i + 1; m <= j; ++m) t.heading[m] = flip(t.heading[m]);
      for (int m = i + 1; m <= j; ++m) pos[t.order[m]] = m;
      return j;
    }
  }
  return -1;
}

// One sweep of reverse_after over the tour.
bool reverse_stretch(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t) {
  const int n = static_cast<int>(t.order.size());
  if (c.headings() % 2 != 0 || n < 4) return false;
  std::vector<int> pos = positions(t);
  bool improved = false;
  for (int i = 0; i < n - 1; ++i) improved = reverse_after(c, near, t, pos, i) >= 0 || improved;
  return improved;
}

void local_search(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                  const std::function<bool()>& keep_going) {
  const auto stop = [&] { return keep_going && !keep_going(); };
  for (;;) {
    while (!stop() && (relocate(c, near, t) || reverse_stretch(c, near, t))) {
    }
    if (stop()) {
      best_headings(c, t);  // the headings for the order reached
      return;
    }
    const double before = length(c, t);
    best_headings(c, t);
    if (length(c, t) >= before - 1e-9) return;
  }
}

namespace {

// Re-chooses the headings of the stretches within `reach` positions of the
// weeds given (by the path DP, each stretch's ends fixed); the whole cycle's
// headings where the stretches would cover nearly all of it.
void rechoose_headings_around(const DubinsCosts& c, Tour& t, const std::vector<int>& pos, const std::vector<int>& weeds) {
  // One position either side: two found the same plans on the dense fields
  // (benchmarks/dense_search_bench), at a third more time per kick.
  constexpr int kReach = 1;
  const int n = t.size(), first = t.anchor >= 0 ? 1 : 0;  // an open path's start keeps its heading
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  for (int w : weeds)
    for (int d = -kReach; d <= kReach; ++d) {
      const int p = pos[w] + d;
      if (p >= first && p < n) in[static_cast<std::size_t>(p)] = 1;
    }
  if (std::count(in.begin(), in.end(), 1) >= n - 3) {
    best_headings(c, t);
    return;
  }
  for (int a = 0; a < n; ++a) {
    if (!in[static_cast<std::size_t>(a)]) continue;
    int b = a;
    while (b + 1 < n && in[static_cast<std::size_t>(b + 1)]) ++b;
    rechoose_headings(c, t, a, b);
    a = b;
  }
}

}  // namespace

void local_search_around(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                         std::vector<int> around) {
  const int n = t.size();
  if (n < 4) return;
  std::vector<int> pos = positions(t);
  rechoose_headings_around(c, t, pos, around);
  std::vector<char> queued(static_cast<std::size_t>(n), 0);
  std::vector<int> queue, touched = around;
  auto push = [&](int weed) {
    if (queued[static_cast<std::size_t>(weed)]) return;
    queued[static_cast<std::size_t>(weed)] = 1;
    queue.push_back(weed);
    touched.push_back(weed);
  };
  for (int w : around) push(w);
  const bool two_opt = c.headings() % 2 == 0;
  while (!queue.empty()) {
    const int w = queue.back();
    queue.pop_back();
    queued[static_cast<std::size_t>(w)] = 0;
    const int i = pos[w];
    const int before = t.order[t.previous(i)], after = t.order[t.next(i)];
    if (relocate_at(c, near, t, pos, i)) {
      for (int v : {w, before, after, t.order[t.previous(pos[w])], t.order[t.next(pos[w])]}) push(v);
      continue;
    }
    if (!two_opt) continue;
    for (int at : {i, i - 1}) {
      if (at < 0 || at >= n - 1) continue;
      const int j = reverse_after(c, near, t, pos, at);
      if (j < 0) continue;
      for (int v : {t.order[at], t.order[at + 1], t.order[j], t.order[t.next(j)]}) push(v);
      break;
    }
  }
  rechoose_headings_around(c, t, pos, touched);
}

// Best headings for positions a..b (no wrap) with the headings before and
// after them fixed; returns the change of the tour's length (never > 0).
double rechoose_headings(const DubinsCosts& c, Tour& t, int a, int b) {
  const int run = b - a + 1, before = t.previous(a), after = t.next(b);
  double old_cost = edge(c, t, before);
  for (int i = a; i <= b; ++i) old_cost += edge(c, t, i);
  auto start_cost = [&](int h) { return c(t.order[before], t.heading[before], t.order[a], h); };
  auto edge_cost = [&](int i, int ha, int hb) { return c(t.order[a + i], ha, t.order[a + i + 1], hb); };
  auto end_cost = [&](int h) { return c(t.order[b], h, t.order[after], t.heading[after]); };
  const std::vector<int> h = best_path_headings(run, c.headings(), start_cost, edge_cost, end_cost);
  double new_cost = start_cost(h[0]) + end_cost(h[run - 1]);
  for (int i = 0; i + 1 < run; ++i) new_cost += edge_cost(i, h[i], h[i + 1]);
  std::copy(h.begin(), h.end(), t.heading.begin() + a);
  return new_cost - old_cost;
}

}  // namespace rumex::dtsp::detail
