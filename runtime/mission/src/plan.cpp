#include "rumex/mission/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rumex::mission {

const char* to_string(Method method) {
  switch (method) {
    case Method::kCoupled: return "coupled";
    case Method::kDecoupled: return "decoupled";
    case Method::kEuclidean: return "euclidean";
    case Method::kExact: return "exact";
  }
  return "unknown";
}

Tour tour_through(const std::vector<int>& order, const std::vector<dubins::Pose>& stops, double turning_radius_m,
                  const std::optional<dubins::Pose>& start) {
  if (stops.size() < 2) throw std::invalid_argument("a tour needs at least 2 stops");
  if (order.size() != stops.size()) throw std::invalid_argument("a tour needs one weed index per stop");
  Tour t{order, stops, {}, 0.0, start};
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const dubins::Pose& from = start ? (i == 0 ? *start : stops[i - 1]) : stops[i];
    const dubins::Pose& to = start ? stops[i] : stops[(i + 1) % stops.size()];
    t.segments.push_back(dubins::shortest_path(from, to, turning_radius_m));
    t.length_m += t.segments.back().length_m();
  }
  return t;
}

std::size_t entry_stop(const std::vector<dubins::Pose>& stops, const dubins::Pose& start, double turning_radius_m) {
  std::size_t best = 0;
  double best_length = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const double l = dubins::shortest_path(start, stops[i], turning_radius_m).length_m();
    if (l < best_length) best_length = l, best = i;
  }
  return best;
}

FieldReference reference_lengths(const Field& field) {
  dtsp::EuclideanTour tour = dtsp::euclidean_tour(field.weeds);
  const double bound = dtsp::held_karp_bound(field.weeds, 300, tour.length_m);
  return {tour.length_m, bound, std::move(tour.order)};
}

void check_against_field(const Field& field, double robot_radius_m, PlannedTour& planned) {
  planned.outside_fence = stretches_outside(planned.tour.segments, field.boundary, robot_radius_m);
  planned.through_obstacles.clear();
  for (std::size_t k = 0; k < field.obstacles.size(); ++k)
    for (const Stretch& s : stretches_within(planned.tour.segments, field.obstacles[k], robot_radius_m))
      planned.through_obstacles.push_back({static_cast<int>(k), s});
}

PlannedTour plan_field(const Field& field, Method method, const PlanSettings& settings, double robot_radius_m) {
  const auto start = std::chrono::steady_clock::now();
  dtsp::Plan plan = method == Method::kCoupled     ? dtsp::plan_coupled(field.weeds, settings.planner)
                    : method == Method::kDecoupled ? dtsp::plan_decoupled(field.weeds, settings.planner)
                    : method == Method::kExact     ? dtsp::plan_exact(field.weeds, settings.planner)
                                                   : dtsp::plan_euclidean(field.weeds, settings.planner);
  // Both answer the generalized TSP on K headings; finer ones still shorten it.
  if ((method == Method::kCoupled || method == Method::kExact) && settings.refine_headings > 0)
    plan = dtsp::refine_headings(field.weeds, plan, settings.refine_headings, settings.planner.turning_radius_m,
                                 settings.planner.open);
  std::vector<dubins::Pose> stops;
  for (std::size_t i = 0; i < plan.order.size(); ++i) {
    const dtsp::Weed& w = field.weeds[plan.order[i]];
    stops.push_back({w.x_m, w.y_m, plan.headings_rad[i]});
  }
  if (settings.planner.open && plan.closed) {
    // The baselines plan closed tours: enter theirs where the drive would.
    const auto first = static_cast<std::ptrdiff_t>(
        entry_stop(stops, settings.planner.open->start, settings.planner.turning_radius_m));
    std::rotate(plan.order.begin(), plan.order.begin() + first, plan.order.end());
    std::rotate(stops.begin(), stops.begin() + first, stops.end());
  }
  PlannedTour planned;
  planned.method = method;
  const std::optional<dubins::Pose> open_start =
      settings.planner.open ? std::optional(settings.planner.open->start) : std::nullopt;
  planned.tour = tour_through(plan.order, stops, settings.planner.turning_radius_m, open_start);
  planned.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  check_against_field(field, robot_radius_m, planned);
  return planned;
}

}  // namespace rumex::mission
