#include "rumex/dtsp/live_tour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "cycle_dp.hpp"
#include "field_checks.hpp"

namespace rumex::dtsp {
namespace {

// Two weeds closer than this are one weed seen twice (a camera's repeated
// detection): the tour holds it already, or it was treated.
constexpr double kSameWeed_m = 1e-3;

void check_options(const LiveTourOptions& o) {
  if (!std::isfinite(o.turning_radius_m) || o.turning_radius_m <= 0.0)
    throw std::invalid_argument("live tour: turning radius must be a positive finite number of metres");
  if (o.headings < 1 || o.headings > 360) throw std::invalid_argument("live tour: headings must be 1 ... 360");
  if (o.places < 1) throw std::invalid_argument("live tour: places must be >= 1");
  if (o.repair_reach < 0) throw std::invalid_argument("live tour: repair reach must be >= 0");
  if (o.end && !(std::isfinite(o.end->x_m) && std::isfinite(o.end->y_m) && std::isfinite(o.end->heading_rad)))
    throw std::invalid_argument("live tour: the end pose must be finite");
}

void check_position(const Weed& w) {
  if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m))
    throw std::invalid_argument("live tour: a weed's position must be finite");
  if (std::abs(w.x_m) > kMaxCoordinate_m || std::abs(w.y_m) > kMaxCoordinate_m)
    throw std::invalid_argument("live tour: a weed lies beyond the largest coordinate, 1e7 m");
}

double grid_heading(int h, int k) { return 2.0 * std::numbers::pi * h / k; }

}  // namespace

LiveTour::LiveTour(const std::vector<Weed>& weeds, const Plan& plan, LiveTourOptions options)
    : options_(std::move(options)), next_id_(static_cast<int>(weeds.size())) {
  check_options(options_);
  if (plan.order.size() != weeds.size() || plan.headings_rad.size() != weeds.size())
    throw std::invalid_argument("live tour: the plan must visit every weed once, with a heading each");
  std::vector<char> seen(weeds.size(), 0);
  for (std::size_t i = 0; i < plan.order.size(); ++i) {
    const int w = plan.order[i];
    if (w < 0 || w >= static_cast<int>(weeds.size()) || seen[w])
      throw std::invalid_argument("live tour: the plan's order is not a permutation of the weeds");
    if (!std::isfinite(plan.headings_rad[i])) throw std::invalid_argument("live tour: the plan's headings must be finite");
    check_position(weeds[w]);
    seen[w] = 1;
    stops_.push_back({w, weeds[w], plan.headings_rad[i]});
  }
}

double LiveTour::plain_m(const dubins::Pose& from, const dubins::Pose& to) const {
  return dubins::shortest_path(from, to, options_.turning_radius_m).length_m();
}

double LiveTour::edge_m(const dubins::Pose& from, const dubins::Pose& to) const {
  return options_.free_space ? options_.free_space->length_m(from, to, options_.turning_radius_m) : plain_m(from, to);
}

bool LiveTour::contains(int id) const {
  return std::any_of(stops_.begin(), stops_.end(), [&](const LiveStop& s) { return s.id == id; });
}

std::size_t LiveTour::position_of(int id) const {
  const auto it = std::find_if(stops_.begin(), stops_.end(), [&](const LiveStop& s) { return s.id == id; });
  if (it == stops_.end()) throw std::invalid_argument("live tour: no weed with id " + std::to_string(id) + " in the tour");
  return static_cast<std::size_t>(it - stops_.begin());
}

double LiveTour::length_m(const std::optional<dubins::Pose>& robot) const { return length_of(stops_, robot); }

double LiveTour::length_of(const std::vector<LiveStop>& stops, const std::optional<dubins::Pose>& robot) const {
  if (stops.empty()) return robot && options_.end ? edge_m(*robot, *options_.end) : 0.0;
  double total = robot ? edge_m(*robot, stops.front().pose()) : 0.0;
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) total += edge_m(stops[i].pose(), stops[i + 1].pose());
  if (options_.end) total += edge_m(stops.back().pose(), *options_.end);
  return total;
}

int LiveTour::add_weed(const Weed& weed) {
  check_position(weed);
  if (options_.free_space && options_.free_space->space().clearance_m(freespace::Point{weed.x_m, weed.y_m}) < 0.0)
    throw std::invalid_argument("live tour: the weed at (" + std::to_string(weed.x_m) + ", " + std::to_string(weed.y_m) +
                                ") lies where the robot cannot stand (an obstacle's clearance, or outside the fence)");
  for (const LiveStop& s : stops_)
    if (detail::distance(s.weed, weed) < kSameWeed_m)
      throw std::invalid_argument("live tour: the weed is within 1 mm of weed " + std::to_string(s.id) +
                                  ", already in the tour");
  for (const LiveStop& s : done_)
    if (detail::distance(s.weed, weed) < kSameWeed_m)
      throw std::invalid_argument("live tour: the weed is within 1 mm of weed " + std::to_string(s.id) +
                                  ", treated already");
  const int id = next_id_++;
  insert_stop({id, weed, 0.0});
  return id;
}

void LiveTour::insert_stop(const LiveStop& stop) {
  const Weed& weed = stop.weed;
  const int k = options_.headings;
  auto candidate = [&](int h) { return dubins::Pose{weed.x_m, weed.y_m, grid_heading(h, k)}; };

  if (stops_.empty()) {  // the only stop: the heading that reaches the end soonest
    int best = 0;
    if (options_.end)
      for (int h = 1; h < k; ++h)
        if (edge_m(candidate(h), *options_.end) < edge_m(candidate(best), *options_.end)) best = h;
    stops_.push_back({stop.id, weed, grid_heading(best, k)});
    return;
  }

  // The places: after position p, between stops p and p + 1 (or after the
  // last), next to one of the weed's nearest stops; never before stop 0.
  const int n = static_cast<int>(stops_.size());
  std::vector<int> nearest(n);
  for (int i = 0; i < n; ++i) nearest[i] = i;
  const int near_count = std::min(n, options_.places);
  auto closer = [&](int a, int b) {
    return detail::distance(stops_[a].weed, weed) < detail::distance(stops_[b].weed, weed);
  };
  std::nth_element(nearest.begin(), nearest.begin() + (near_count - 1), nearest.end(), closer);
  std::vector<int> after;
  for (int j = 0; j < near_count; ++j) {
    if (nearest[j] >= 1) after.push_back(nearest[j] - 1);
    after.push_back(nearest[j]);
  }
  std::sort(after.begin(), after.end());
  after.erase(std::unique(after.begin(), after.end()), after.end());

  // Each place at each heading, priced first by plain Dubins lengths (a
  // lower bound for the free ones), then exactly in that order until no
  // bound can beat the best: the cheapest place among obstacles, with few
  // detour searches.
  struct Option {
    double bound_m;
    int after, heading;
  };
  std::vector<Option> priced;
  priced.reserve(after.size() * k);
  std::vector<double> removed_m(n, 0.0);  // what the edge out of stop p costs now
  for (int p : after) {
    const dubins::Pose a = stops_[p].pose();
    const std::optional<dubins::Pose> b = p + 1 < n ? std::optional(stops_[p + 1].pose()) : options_.end;
    removed_m[p] = b ? edge_m(a, *b) : 0.0;
    for (int h = 0; h < k; ++h) {
      const dubins::Pose w = candidate(h);
      priced.push_back({plain_m(a, w) + (b ? plain_m(w, *b) : 0.0) - removed_m[p], p, h});
    }
  }
  Option best = priced.front();
  if (options_.free_space) {
    std::sort(priced.begin(), priced.end(), [](const Option& x, const Option& y) { return x.bound_m < y.bound_m; });
    double best_m = std::numeric_limits<double>::infinity();
    for (const Option& o : priced) {
      if (o.bound_m >= best_m) break;
      const dubins::Pose w = candidate(o.heading);
      const std::optional<dubins::Pose> b = o.after + 1 < n ? std::optional(stops_[o.after + 1].pose()) : options_.end;
      const double added = edge_m(stops_[o.after].pose(), w) + (b ? edge_m(w, *b) : 0.0) - removed_m[o.after];
      if (added < best_m) best_m = added, best = o;
    }
  } else {  // plain lengths: the bound is the price
    for (const Option& o : priced)
      if (o.bound_m < best.bound_m) best = o;
  }
  const int at = best.after + 1;
  stops_.insert(stops_.begin() + at, LiveStop{stop.id, weed, grid_heading(best.heading, k)});
  repair_headings(std::max(1, at - options_.repair_reach),
                  std::min(static_cast<int>(stops_.size()) - 1, at + options_.repair_reach));
}

// A path DP over the stops first..last, each at K grid headings or its own,
// between the fixed pose before them and the one after (or the open end),
// on plain Dubins lengths; among obstacles the result is kept only if its
// free length is no longer.
void LiveTour::repair_headings(int first, int last) {
  if (first < 1 || first > last) return;
  const int k = options_.headings, run = last - first + 1;
  auto heading = [&](int i, int h) { return h == k ? stops_[first + i].heading_rad : grid_heading(h, k); };
  auto pose = [&](int i, int h) { return dubins::Pose{stops_[first + i].weed.x_m, stops_[first + i].weed.y_m, heading(i, h)}; };
  const dubins::Pose before = stops_[first - 1].pose();
  const std::optional<dubins::Pose> after =
      last + 1 < static_cast<int>(stops_.size()) ? std::optional(stops_[last + 1].pose()) : options_.end;
  const std::vector<int> chosen = detail::best_path_headings(
      run, k + 1, [&](int h) { return plain_m(before, pose(0, h)); },
      [&](int i, int ha, int hb) { return plain_m(pose(i, ha), pose(i + 1, hb)); },
      [&](int h) { return after ? plain_m(pose(run - 1, h), *after) : 0.0; });

  auto window_m = [&](const std::vector<dubins::Pose>& poses) {
    double total = edge_m(before, poses.front());
    for (int i = 0; i + 1 < run; ++i) total += edge_m(poses[i], poses[i + 1]);
    return after ? total + edge_m(poses.back(), *after) : total;
  };
  std::vector<dubins::Pose> now, then;
  for (int i = 0; i < run; ++i) {
    now.push_back(pose(i, k));
    then.push_back(pose(i, chosen[i]));
  }
  if (window_m(then) >= window_m(now)) return;
  for (int i = 0; i < run; ++i) stops_[first + i].heading_rad = heading(i, chosen[i]);
}

void LiveTour::remove_weed(int id) {
  const int at = static_cast<int>(position_of(id));
  stops_.erase(stops_.begin() + at);
  // The neighbours now meet: their headings were chosen for the weed between.
  repair_headings(std::max(1, at - options_.repair_reach),
                  std::min(static_cast<int>(stops_.size()) - 1, at + options_.repair_reach - 1));
}

void LiveTour::weed_done(int id) {
  const auto at = stops_.begin() + static_cast<std::ptrdiff_t>(position_of(id));
  done_.push_back(*at);
  stops_.erase(at);
}

bool LiveTour::adopt(std::vector<LiveStop> better) {
  if (better.size() != stops_.size()) throw std::invalid_argument("live tour: a plan to adopt must hold the tour's weeds");
  if (!stops_.empty() && (better.front().id != stops_.front().id ||
                          better.front().heading_rad != stops_.front().heading_rad))
    throw std::invalid_argument("live tour: a plan to adopt must keep the stop driven to now, at its heading");
  std::vector<int> ids, theirs;
  for (const LiveStop& s : stops_) ids.push_back(s.id);
  for (const LiveStop& s : better) {
    if (!std::isfinite(s.heading_rad)) throw std::invalid_argument("live tour: a plan to adopt has a non-finite heading");
    theirs.push_back(s.id);
  }
  std::sort(ids.begin(), ids.end());
  std::sort(theirs.begin(), theirs.end());
  if (ids != theirs) throw std::invalid_argument("live tour: a plan to adopt must hold exactly the tour's weeds");
  for (LiveStop& s : better) s.weed = stops_[position_of(s.id)].weed;  // positions are the tour's, not the caller's copy
  if (length_of(better, std::nullopt) >= length_of(stops_, std::nullopt)) return false;
  stops_ = std::move(better);
  return true;
}

bool LiveTour::adopt_rebased(const std::vector<LiveStop>& earlier) {
  if (stops_.empty() || earlier.empty() || earlier.front().id != stops_.front().id ||
      earlier.front().heading_rad != stops_.front().heading_rad)
    throw std::invalid_argument("live tour: a plan to adopt must keep the stop driven to now, at its heading");
  std::vector<int> theirs;
  for (const LiveStop& s : earlier) {
    if (!std::isfinite(s.heading_rad)) throw std::invalid_argument("live tour: a plan to adopt has a non-finite heading");
    theirs.push_back(s.id);
  }
  std::sort(theirs.begin(), theirs.end());
  if (std::adjacent_find(theirs.begin(), theirs.end()) != theirs.end())
    throw std::invalid_argument("live tour: a plan to adopt holds a weed twice");
  // The earlier plan's order of the weeds still here, then the ones found
  // since, each put in as if just seen: a copy, so that the tour is left as
  // it was if the result is no shorter.
  std::unordered_map<int, const Weed*> here;  // the tour's weeds by id
  for (const LiveStop& s : stops_) here.emplace(s.id, &s.weed);
  LiveTour rebased = *this;
  rebased.stops_.clear();
  for (const LiveStop& s : earlier)
    if (const auto it = here.find(s.id); it != here.end()) rebased.stops_.push_back({s.id, *it->second, s.heading_rad});
  for (const LiveStop& s : stops_)
    if (!std::binary_search(theirs.begin(), theirs.end(), s.id)) rebased.insert_stop(s);
  return adopt(std::move(rebased.stops_));
}

}  // namespace rumex::dtsp
