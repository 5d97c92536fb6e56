#include "rumex/mission/plan.hpp"

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/dtsp/turning_bound.hpp"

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
  Tour t{order, stops, {}, 0.0, start, {}};
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const dubins::Pose& from = start ? (i == 0 ? *start : stops[i - 1]) : stops[i];
    const dubins::Pose& to = start ? stops[i] : stops[(i + 1) % stops.size()];
    t.segments.push_back(dubins::shortest_path(from, to, turning_radius_m));
    t.length_m += t.segments.back().length_m();
  }
  return t;
}

std::vector<dubins::Path> Tour::leg(std::size_t i) const {
  if (i < detours.size() && !detours[i].empty()) return detours[i];
  return {segments.at(i)};
}

std::vector<dubins::Path> Tour::driven_paths() const {
  std::vector<dubins::Path> all;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::vector<dubins::Path> piece = leg(i);
    all.insert(all.end(), piece.begin(), piece.end());
  }
  return all;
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

FieldReference reference_lengths(const Field& field, std::optional<double> bound_seconds, dtsp::PhaseClock* phases) {
  dtsp::EuclideanTour tour = dtsp::euclidean_tour(field.weeds);
  if (phases) phases->end("Euclidean tour");
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (bound_seconds)
    deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(*bound_seconds));
  const double bound = dtsp::held_karp_bound(field.weeds, 300, tour.length_m, deadline);
  if (phases) phases->end("lower bound");
  return {tour.length_m, bound, std::move(tour.order)};
}

void check_against_field(const Field& field, double robot_radius_m, PlannedTour& planned) {
  // What is driven, leg by leg; a stretch keeps its segment's index and its
  // arc length along the whole leg.
  planned.outside_fence.clear();
  planned.through_obstacles.clear();
  for (std::size_t i = 0; i < planned.tour.segments.size(); ++i) {
    double offset_m = 0.0;
    for (const dubins::Path& path : planned.tour.leg(i)) {
      auto placed = [&](Stretch s) {
        s.segment = static_cast<int>(i);
        s.from_m += offset_m, s.to_m += offset_m;
        return s;
      };
      for (const Stretch& s : stretches_outside({path}, field.boundary, robot_radius_m))
        planned.outside_fence.push_back(placed(s));
      for (std::size_t k = 0; k < field.obstacles.size(); ++k)
        for (const Stretch& s : stretches_within({path}, field.obstacles[k], robot_radius_m))
          planned.through_obstacles.push_back({static_cast<int>(k), placed(s)});
      offset_m += path.length_m();
    }
  }
}

namespace {

// Each blocked segment's detour, as the free-space lengths priced it (a
// segment that has one already keeps it). Where none keeps the plan's
// margin (a pose with less room than that to turn away in), one that keeps
// kTightMargin_m: a detour the controller can follow beats a segment it is
// held on in front of the obstacle.
void add_detours(const dtsp::FreeSpaceLengths& lengths, double rho, Tour& tour) {
  tour.detours.resize(tour.segments.size());
  std::optional<freespace::FreeSpace> tight;
  for (std::size_t i = 0; i < tour.segments.size(); ++i) {
    const dubins::Path& segment = tour.segments[i];
    if (!tour.detours[i].empty() || lengths.space().is_free(segment)) continue;
    detour::Detour d = lengths.chain(segment.start, segment.end(), rho);
    if (!d.found()) {
      if (!tight) {
        const double robot_radius_m = lengths.space().robot_radius_m() - kPlanMargin_m;
        tight.emplace(lengths.space().shapes(), robot_radius_m + kTightMargin_m);
      }
      if (!tight->is_free(segment)) d = detour::find_detour(*tight, segment.start, segment.end(), rho);
    }
    if (!d.found()) continue;  // reported by the checks; the follower and the controller's constraints handle it
    tour.length_m += d.length_m - segment.length_m();
    tour.detours[i] = std::move(d.paths);
  }
}

}  // namespace

freespace::FreeSpace planning_space(const Field& field, double robot_radius_m) {
  return freespace::FreeSpace(field_shapes(field), robot_radius_m + kPlanMargin_m);
}

void add_detours(const Field& field, double robot_radius_m, double turning_radius_m, Tour& tour) {
  if (field.boundary.empty() && field.obstacles.empty()) return;
  add_detours(dtsp::FreeSpaceLengths(planning_space(field, robot_radius_m)), turning_radius_m, tour);
}

PlannedTour plan_field(const Field& field, Method method, const PlanSettings& settings, double robot_radius_m) {
  const auto start = std::chrono::steady_clock::now();
  dtsp::PhaseClock clock;
  dtsp::PlanOptions options = settings.planner;
  if (!options.free_space && (!field.boundary.empty() || !field.obstacles.empty()))
    options.free_space = std::make_shared<dtsp::FreeSpaceLengths>(planning_space(field, robot_radius_m));
  dtsp::Plan plan = method == Method::kCoupled     ? dtsp::plan_coupled(field.weeds, options)
                    : method == Method::kDecoupled ? dtsp::plan_decoupled(field.weeds, options)
                    : method == Method::kExact     ? dtsp::plan_exact(field.weeds, options)
                                                   : dtsp::plan_euclidean(field.weeds, options);
  clock.end_as(plan.phases, "planner");
  const double search_length_m = plan.length_m;
  std::optional<double> turning_bound_m;
  const bool on_candidates = method == Method::kCoupled || method == Method::kExact;
  if (on_candidates && settings.turning_bound && plan.length_m > 0.0) {
    dtsp::TurningBoundOptions bound;
    bound.turning_radius_m = options.turning_radius_m;
    bound.headings_rad = dtsp::candidate_headings(options.headings);
    bound.open = options.open;
    if (!options.open) bound.held_karp_m = settings.held_karp_m;
    bound.tour_length_m = plan.length_m;
    bound.deadline = settings.turning_bound_deadline;
    const dtsp::TurningBound turning = dtsp::turning_bound(field.weeds, bound);
    if (turning.charged) turning_bound_m = turning.length_m;
    clock.end("turning bound");
  }
  // Both answer the generalized TSP on K headings; finer ones still shorten it.
  int fine_headings = 0;
  if (on_candidates && settings.refine_headings > 0) {
    plan = dtsp::refine_headings(field.weeds, plan, settings.refine_headings, settings.planner.turning_radius_m,
                                 settings.planner.open, options.free_space.get(), settings.refine_deadline);
    fine_headings = plan.fine_headings;
    clock.end("refine headings");
  }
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
  if (options.free_space) add_detours(*options.free_space, settings.planner.turning_radius_m, planned.tour);
  clock.end("tour and detours");
  planned.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  check_against_field(field, robot_radius_m, planned);
  clock.end("fence and obstacle checks");
  planned.phases = clock.phases();
  planned.fine_headings = fine_headings;
  planned.search_length_m = on_candidates ? search_length_m : planned.tour.length_m;
  planned.search_headings = options.headings;
  planned.turning_bound_m = turning_bound_m;
  return planned;
}

}  // namespace rumex::mission
