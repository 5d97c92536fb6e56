#include "window_reorder.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "cycle_dp.hpp"

namespace rumex::dtsp::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The best order of the stretch's weeds between two fixed nodes.
class StretchSearch {
 public:
  StretchSearch(const DubinsCosts& c, int window) : c_(c), k_(c.headings()), window_(window) {
    cost_.assign(window, std::vector<double>(k_));
    used_.assign(window, 0);
    order_.assign(window, 0);
    between_.resize(static_cast<std::size_t>(window) * window * k_ * k_);
    from_before_.resize(static_cast<std::size_t>(window) * k_);
    to_after_.resize(static_cast<std::size_t>(window) * k_);
  }

  // weeds[0..window) between (before, before_heading) and (after,
  // after_heading); the best order shorter than `to_beat`, or empty.
  std::vector<int> best_order(const std::vector<int>& weeds, int before, int before_heading, int after,
                              int after_heading, double to_beat) {
    // Every length the search needs, looked up once: the search reads them
    // hundreds of times, and beyond the full matrix a look-up may mean
    // computing a Dubins path.
    for (int i = 0; i < window_; ++i) {
      for (int h = 0; h < k_; ++h) {
        from_before_[i * k_ + h] = c_(before, before_heading, weeds[i], h);
        to_after_[i * k_ + h] = c_(weeds[i], h, after, after_heading);
      }
      for (int j = 0; j < window_; ++j) {
        if (i == j) continue;
        for (int ha = 0; ha < k_; ++ha)
          for (int hb = 0; hb < k_; ++hb) between_[index(i, j, ha, hb)] = c_(weeds[i], ha, weeds[j], hb);
      }
    }
    best_ = to_beat;
    best_order_.clear();
    std::fill(used_.begin(), used_.end(), 0);
    extend(0);
    return best_order_;
  }

 private:
  std::size_t index(int i, int j, int ha, int hb) const {
    return ((static_cast<std::size_t>(i) * window_ + j) * k_ + ha) * k_ + hb;
  }

  void extend(int depth) {
    if (depth == window_) {
      double total = kInf;
      const int last = order_[depth - 1];
      for (int h = 0; h < k_; ++h) total = std::min(total, cost_[depth - 1][h] + to_after_[last * k_ + h]);
      if (total < best_ - 1e-9) {
        best_ = total;
        best_order_ = order_;
      }
      return;
    }
    for (int i = 0; i < window_; ++i) {
      if (used_[i]) continue;
      std::vector<double>& here = cost_[depth];
      double cheapest = kInf;
      for (int hb = 0; hb < k_; ++hb) {
        double v = kInf;
        if (depth == 0) {
          v = from_before_[i * k_ + hb];
        } else {
          const int previous = order_[depth - 1];
          for (int ha = 0; ha < k_; ++ha) v = std::min(v, cost_[depth - 1][ha] + between_[index(previous, i, ha, hb)]);
        }
        here[hb] = v;
        cheapest = std::min(cheapest, v);
      }
      if (cheapest >= best_ - 1e-9) continue;  // every length is >= 0: no completion can win
      used_[i] = 1;
      order_[depth] = i;
      extend(depth + 1);
      used_[i] = 0;
    }
  }

  const DubinsCosts& c_;
  int k_;
  int window_;
  double best_ = kInf;
  std::vector<std::vector<double>> cost_;  // [depth][heading]: best cost into the depth-th weed
  std::vector<char> used_;
  std::vector<int> order_, best_order_;
  std::vector<double> between_, from_before_, to_after_;  // the stretch's lengths
};

}  // namespace

bool reorder_windows(const DubinsCosts& c, Tour& t, int window) {
  const int n = t.size();
  if (window < 2 || n < window + 2) return false;
  StretchSearch search(c, window);
  std::vector<int> weeds(window);
  bool improved = false;
  const int first = t.anchor < 0 ? 0 : 1;
  for (int a = first; a + window <= n; ++a) {
    const int before = t.previous(a), after = t.next(a + window - 1);
    double current = edge(c, t, before);
    for (int i = a; i < a + window; ++i) current += edge(c, t, i);
    for (int i = 0; i < window; ++i) weeds[i] = t.order[a + i];
    const std::vector<int> best = search.best_order(weeds, t.order[before], t.heading[before], t.order[after],
                                                    t.heading[after], current);
    if (best.empty()) continue;
    for (int i = 0; i < window; ++i) t.order[a + i] = weeds[best[i]];
    const auto h = best_path_headings(
        window, c.headings(), [&](int hb) { return c(t.order[before], t.heading[before], t.order[a], hb); },
        [&](int i, int ha, int hb) { return c(t.order[a + i], ha, t.order[a + i + 1], hb); },
        [&](int ha) { return c(t.order[a + window - 1], ha, t.order[after], t.heading[after]); });
    std::copy(h.begin(), h.end(), t.heading.begin() + a);
    improved = true;
  }
  return improved;
}

}  // namespace rumex::dtsp::detail
