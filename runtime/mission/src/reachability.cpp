// Reachability of each weed from the field's most open weed: a cheap proof by
// free plain Dubins paths between neighbours first, detour searches only for
// the weeds that proof leaves out.
#include "rumex/mission/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "rumex/freespace/free_space.hpp"
#include "rumex/mission/geometry.hpp"
#include "rumex/mission/plan.hpp"

namespace rumex::mission {

const char* to_string(Unreachable why) {
  switch (why) {
    case Unreachable::kNoRoom: return "no room";
    case Unreachable::kNoPath: return "no path";
    case Unreachable::kSearchGaveUp: return "search gave up";
  }
  return "unknown";
}

namespace {

constexpr double kTwoPi = 6.283185307179586;
// Neighbours each reachable weed tries to prove reachable by plain paths: a
// few, as the planner's edges that matter run between near weeds.
constexpr std::size_t kNeighbours = 6;

class Reachability {
 public:
  Reachability(const Field& field, double rho, double robot_radius_m, int headings, const detour::SearchLimits& limits)
      : weeds_(field.weeds),
        space_(field_shapes(field), robot_radius_m + kPlanMargin_m),
        rho_(rho),
        headings_(headings),
        limits_(limits),
        proven_(weeds_.size()),
        gave_up_(weeds_.size(), false) {}

  std::vector<UnreachableWeed> run() {
    std::vector<UnreachableWeed> out;
    std::vector<bool> room(weeds_.size());
    int reference = -1;
    double most_room_m = -1.0;
    for (std::size_t i = 0; i < weeds_.size(); ++i) {
      const double clearance_m = space_.clearance_m(freespace::Point{weeds_[i].x_m, weeds_[i].y_m});
      room[i] = clearance_m >= 0.0;
      if (clearance_m > most_room_m) most_room_m = clearance_m, reference = static_cast<int>(i);
    }
    if (reference >= 0 && room[reference]) {
      seed(reference);
      grow(room);
      search_the_rest(room);
    }
    for (std::size_t i = 0; i < weeds_.size(); ++i) {
      const int weed = static_cast<int>(i);
      if (!room[i]) out.push_back({weed, Unreachable::kNoRoom});
      else if (proven_[i].empty()) out.push_back({weed, gave_up_[i] ? Unreachable::kSearchGaveUp : Unreachable::kNoPath});
    }
    return out;
  }

 private:
  dubins::Pose pose(int weed, int k) const {
    return {weeds_[weed].x_m, weeds_[weed].y_m, kTwoPi * k / headings_};
  }

  bool free(const dubins::Pose& from, const dubins::Pose& to) const {
    return space_.is_free(dubins::shortest_path(from, to, rho_));
  }

  // The reference's heading 0, and each other heading it can turn to on the
  // spot and back (a loop through the weed): poses mutually reachable.
  void seed(int reference) {
    proven_[reference].push_back(0);
    for (int k = 1; k < headings_; ++k)
      if (free(pose(reference, 0), pose(reference, k)) && free(pose(reference, k), pose(reference, 0)))
        proven_[reference].push_back(k);
    queue_.push_back(reference);
  }

  // A pose of `to` entered by a free plain path from a proven pose of `from`,
  // and left by one back to a proven pose of `from`: reachable both ways.
  bool link(int from, int to) {
    for (int b = 0; b < headings_; ++b) {
      const dubins::Pose at = pose(to, b);
      auto in = [&](int a) { return free(pose(from, a), at); };
      auto out = [&](int c) { return free(at, pose(from, c)); };
      if (std::any_of(proven_[from].begin(), proven_[from].end(), in) &&
          std::any_of(proven_[from].begin(), proven_[from].end(), out)) {
        proven_[to].push_back(b);
        return true;
      }
    }
    return false;
  }

  std::vector<int> nearest(int weed, std::size_t count) const {
    std::vector<int> others;
    for (std::size_t j = 0; j < weeds_.size(); ++j)
      if (static_cast<int>(j) != weed) others.push_back(static_cast<int>(j));
    auto distance = [&](int j) { return std::hypot(weeds_[j].x_m - weeds_[weed].x_m, weeds_[j].y_m - weeds_[weed].y_m); };
    count = std::min(count, others.size());
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(count), others.end(),
                      [&](int a, int b) { return distance(a) < distance(b) || (distance(a) == distance(b) && a < b); });
    others.resize(count);
    return others;
  }

  // Breadth first from the queued weeds over near neighbours.
  void grow(const std::vector<bool>& room) {
    while (!queue_.empty()) {
      const int i = queue_.front();
      queue_.pop_front();
      for (const int j : nearest(i, kNeighbours))
        if (room[j] && proven_[j].empty() && link(i, j)) queue_.push_back(j);
    }
  }

  // Each weed still unproven: a detour search in from the nearest proven
  // weed and, where one is found, out back to it. A weed proven this way
  // seeds the cheap growth again.
  void search_the_rest(const std::vector<bool>& room) {
    for (std::size_t j = 0; j < weeds_.size(); ++j) {
      if (!room[j] || !proven_[j].empty()) continue;
      const int weed = static_cast<int>(j);
      const int from = nearest_proven(weed);
      const dubins::Pose anchor = pose(from, proven_[from].front());
      for (int b = 0; b < headings_ && proven_[j].empty(); ++b) {
        const detour::Detour in = detour::find_detour(space_, anchor, pose(weed, b), rho_, limits_);
        gave_up_[j] = gave_up_[j] || in.status == detour::DetourStatus::kLimitReached;
        if (!in.found()) continue;
        const detour::Detour out = detour::find_detour(space_, pose(weed, b), anchor, rho_, limits_);
        gave_up_[j] = gave_up_[j] || out.status == detour::DetourStatus::kLimitReached;
        if (out.found()) proven_[j].push_back(b);
      }
      if (!proven_[j].empty()) {
        queue_.push_back(weed);
        grow(room);
      }
    }
  }

  int nearest_proven(int weed) const {
    int best = -1;
    double best_m = 0.0;
    for (std::size_t i = 0; i < weeds_.size(); ++i) {
      if (proven_[i].empty()) continue;
      const double d = std::hypot(weeds_[i].x_m - weeds_[weed].x_m, weeds_[i].y_m - weeds_[weed].y_m);
      if (best < 0 || d < best_m) best = static_cast<int>(i), best_m = d;
    }
    return best;
  }

  const std::vector<dtsp::Weed>& weeds_;
  freespace::FreeSpace space_;
  double rho_;
  int headings_;
  detour::SearchLimits limits_;
  std::vector<std::vector<int>> proven_;  // per weed: headings k whose pose is reachable both ways
  std::vector<bool> gave_up_;
  std::deque<int> queue_;
};

}  // namespace

std::vector<UnreachableWeed> unreachable_weeds(const Field& field, double turning_radius_m, double robot_radius_m,
                                               int headings, const detour::SearchLimits& limits) {
  if (!(turning_radius_m > 0.0) || !std::isfinite(turning_radius_m))
    throw std::invalid_argument("unreachable_weeds: the turning radius must be positive and finite");
  if (headings < 1) throw std::invalid_argument("unreachable_weeds: at least 1 heading per weed");
  if (field.boundary.empty() && field.obstacles.empty()) return {};
  return Reachability(field, turning_radius_m, robot_radius_m, headings, limits).run();
}

}  // namespace rumex::mission
