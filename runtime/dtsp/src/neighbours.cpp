#include "neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <queue>

#include "field_checks.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp::detail {
namespace {

// A static 2-d tree over the weeds' indices: each node is the median of its
// range along the axis it splits, x at even depths, y at odd ones. Built in
// O(n log n); one query for m neighbours visits O(log n + m) nodes on fields
// that are not pathological, where the plain scan read all n weeds per weed
// (at 10 000 weeds that scan was 10^8 distances and most of the planner's
// set-up).
class KdTree {
 public:
  explicit KdTree(const std::vector<Weed>& weeds) : weeds_(weeds), index_(weeds.size()) {
    std::iota(index_.begin(), index_.end(), 0);
    build(0, static_cast<int>(index_.size()), 0);
  }

  // The m weeds nearest to weed `a` (not a itself), nearest first, ties by
  // index: exactly what sorting all others by (distance, index) gives.
  std::vector<int> nearest(int a, int m) const {
    if (m <= 0) return {};
    Best best;
    search(a, m, 0, static_cast<int>(index_.size()), 0, best);
    std::vector<int> out(best.size());
    for (auto k = out.size(); k-- > 0; best.pop()) out[k] = best.top().second;
    return out;
  }

 private:
  // A max-heap by (distance, index): its top is the worst of the best so far.
  using Best = std::priority_queue<std::pair<double, int>>;

  static double coordinate(const Weed& w, int axis) { return axis == 0 ? w.x_m : w.y_m; }

  void build(int from, int to, int axis) {
    if (to - from <= 1) return;
    const int middle = from + (to - from) / 2;
    std::nth_element(index_.begin() + from, index_.begin() + middle, index_.begin() + to, [&](int p, int q) {
      return coordinate(weeds_[p], axis) < coordinate(weeds_[q], axis);
    });
    build(from, middle, 1 - axis);
    build(middle + 1, to, 1 - axis);
  }

  void search(int a, int m, int from, int to, int axis, Best& best) const {
    if (from >= to) return;
    const int middle = from + (to - from) / 2;
    const int here = index_[middle];
    if (here != a) {
      const std::pair<double, int> candidate{distance(weeds_[a], weeds_[here]), here};
      if (static_cast<int>(best.size()) < m) {
        best.push(candidate);
      } else if (candidate < best.top()) {
        best.pop();
        best.push(candidate);
      }
    }
    const double offset = coordinate(weeds_[a], axis) - coordinate(weeds_[here], axis);
    const bool left_first = offset < 0.0;
    search(a, m, left_first ? from : middle + 1, left_first ? middle : to, 1 - axis, best);
    // The other side holds only weeds at least |offset| away: skip it when
    // even that is farther than the worst of m found (a tie may still win on
    // its index, so equal distances are searched).
    if (static_cast<int>(best.size()) < m || std::abs(offset) <= best.top().first)
      search(a, m, left_first ? middle + 1 : from, left_first ? to : middle, 1 - axis, best);
  }

  const std::vector<Weed>& weeds_;
  std::vector<int> index_;
};

}  // namespace

std::vector<std::vector<int>> nearest_weeds(const std::vector<Weed>& weeds, int m) {
  const int n = static_cast<int>(weeds.size());
  const int count = std::min(m, n - 1);
  const KdTree tree(weeds);
  std::vector<std::vector<int>> near(n);
  on_two_cores([&](int first, int stride) {
    for (int a = first; a < n; a += stride) near[a] = tree.nearest(a, count);
  });
  return near;
}

std::vector<std::vector<int>> planning_neighbours(const std::vector<Weed>& weeds, double turning_radius_m) {
  if (weeds.size() > kDenseNeighboursUpTo) return nearest_weeds(weeds, kPlanningNeighbours);
  std::vector<std::vector<int>> near = nearest_weeds(weeds, kMostPlanningNeighbours);
  const double reach_m = kNeighbourRadii * turning_radius_m;
  double within = 0.0;
  for (std::size_t i = 0; i < weeds.size(); ++i)
    for (const int j : near[i])
      if (distance(weeds[i], weeds[j]) <= reach_m) ++within;
  const int m = std::clamp(static_cast<int>(std::ceil(within / static_cast<double>(weeds.size()))),
                           kPlanningNeighbours, kMostPlanningNeighbours);
  // (Nearest first, ties by index: the first m of each list are its m-list.)
  for (auto& list : near)
    if (static_cast<int>(list.size()) > m) list.resize(m);
  return near;
}

}  // namespace rumex::dtsp::detail
