#include "rumex/mission/live_drive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "rumex/dtsp/free_space_lengths.hpp"

namespace rumex::mission {
namespace {

// Tries per false weed to find a place the robot could stand on.
constexpr int kPlacementTries = 1000;

// Cells of the coverage grid when no exploration asks for another size, and
// the most cells a grid is given: on a larger field the cells grow (at
// 1e6, 0.5 m cells up to a square of 500 m).
constexpr double kCoverageCell_m = 0.5;
constexpr double kMostCoverageCells = 1e6;

double coverage_cell_m(const std::vector<Point>& region, double wanted_m) {
  double x0 = region.front().x_m, x1 = x0, y0 = region.front().y_m, y1 = y0;
  for (const Point& p : region) {
    x0 = std::min(x0, p.x_m), x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m), y1 = std::max(y1, p.y_m);
  }
  return std::max(wanted_m, std::sqrt((x1 - x0) * (y1 - y0) / kMostCoverageCells));
}

bool in_view(const Camera& camera, std::span<const double> robot, const dtsp::Weed& w) {
  return in_view(camera, dubins::Pose{robot[0], robot[1], robot[2]}, Point{w.x_m, w.y_m});
}

// Where weeds may hide: inside the fence, or (without one) the map's weeds'
// bounding box grown by the camera's range.
std::vector<Point> coverage_region(const Field& field, const WeedMap& map, const Camera& camera) {
  if (field.boundary.size() >= 3) return field.boundary;
  double x0 = map.weeds.front().x_m, x1 = x0, y0 = map.weeds.front().y_m, y1 = y0;
  for (const dtsp::Weed& w : map.weeds) {
    x0 = std::min(x0, w.x_m), x1 = std::max(x1, w.x_m);
    y0 = std::min(y0, w.y_m), y1 = std::max(y1, w.y_m);
  }
  const double grow = std::max(camera.range_m, kCoverageCell_m);
  return {{x0 - grow, y0 - grow}, {x1 + grow, y0 - grow}, {x1 + grow, y1 + grow}, {x0 - grow, y1 + grow}};
}

dtsp::Plan plan_of(const PlannedTour& planned) {
  dtsp::Plan plan;
  plan.order = planned.tour.order;
  for (const dubins::Pose& stop : planned.tour.stops) plan.headings_rad.push_back(stop.heading_rad);
  plan.length_m = planned.tour.length_m;
  plan.closed = false;
  return plan;
}

}  // namespace

WeedMap weed_map(const Field& field, const Discovery& d, double robot_radius_m) {
  if (!(d.known_fraction > 0.0 && d.known_fraction <= 1.0))
    throw std::invalid_argument("known fraction must be in (0, 1]");
  if (!(std::isfinite(d.sensor_range_m) && d.sensor_range_m >= 0.0))
    throw std::invalid_argument("sensor range must be a finite number of metres >= 0");
  if (!(d.field_of_view_rad > 0.0 && d.field_of_view_rad <= 2.0 * std::numbers::pi))
    throw std::invalid_argument("field of view must be in (0, 2 pi] radians");
  if (!(std::isfinite(d.false_detections) && d.false_detections >= 0.0 && d.false_detections <= 10.0))
    throw std::invalid_argument("false detections must be 0 ... 10 per true weed");
  const int n = static_cast<int>(field.weeds.size());
  if (n == 0) throw std::invalid_argument("the field has no weeds");
  std::mt19937_64 rng(d.seed);
  // Weed 0 is always on the map (the robot starts on it unless told
  // otherwise); the others in a seeded shuffle.
  std::vector<int> shuffled(n - 1);
  for (int i = 1; i < n; ++i) shuffled[i - 1] = i;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const int known = std::clamp(static_cast<int>(std::lround(d.known_fraction * n)), 1, n);
  std::vector<int> on_map(shuffled.begin(), shuffled.begin() + (known - 1));
  on_map.push_back(0);
  shuffled.erase(shuffled.begin(), shuffled.begin() + (known - 1));
  std::sort(on_map.begin(), on_map.end());
  WeedMap map;
  map.hidden = shuffled;
  std::sort(map.hidden.begin(), map.hidden.end());
  for (int i : on_map) {
    map.weeds.push_back(field.weeds[i]);
    map.true_index.push_back(i);
  }

  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const dtsp::Weed& w : field.weeds) {
    x0 = std::min(x0, w.x_m), x1 = std::max(x1, w.x_m);
    y0 = std::min(y0, w.y_m), y1 = std::max(y1, w.y_m);
  }
  const freespace::FreeSpace space = planning_space(field, robot_radius_m);
  std::uniform_real_distribution<double> x(x0, std::max(x1, x0 + 1e-3)), y(y0, std::max(y1, y0 + 1e-3));
  const int false_count = static_cast<int>(std::lround(d.false_detections * n));
  for (int k = 0; k < false_count; ++k)
    for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
      const dtsp::Weed w{x(rng), y(rng)};
      const bool apart = std::none_of(field.weeds.begin(), field.weeds.end(), [&](const dtsp::Weed& t) {
        return std::hypot(t.x_m - w.x_m, t.y_m - w.y_m) < 0.1;
      });
      if (!apart || space.clearance_m(freespace::Point{w.x_m, w.y_m}) < 0.0) continue;
      map.weeds.push_back(w);
      map.true_index.push_back(-1);
      break;
    }
  return map;
}

LiveDrive drive_live(const rumex_nlp& model, const Field& field, const Discovery& discovery, const PlanSettings& plan,
                     const DriveSettings& drive_settings, const std::optional<BackgroundSearch>& improve,
                     const std::optional<ExplorationSettings>& explore) {
  const dubins::Pose start = drive_settings.start.value_or(dubins::Pose{field.weeds.at(0).x_m, field.weeds.at(0).y_m, 0.0});
  const double robot_radius_m = drive_settings.nmpc.robot_radius_m;
  LiveDrive live;
  live.map = weed_map(field, discovery, robot_radius_m);

  Field map_field = field;
  map_field.weeds = live.map.weeds;
  PlanSettings map_plan = plan;
  map_plan.planner.open = dtsp::OpenEnds{start, std::nullopt};
  if (map_field.weeds.size() >= 2) {
    live.first_plan = plan_field(map_field, Method::kCoupled, map_plan, robot_radius_m);
  } else {  // the first weed alone: nothing to order
    const dtsp::Weed& only = map_field.weeds.front();
    Tour& tour = live.first_plan.tour;
    tour.order = {0};
    tour.stops = {{only.x_m, only.y_m, start.heading_rad}};
    tour.segments = {dubins::shortest_path(start, tour.stops.front(), plan.planner.turning_radius_m)};
    tour.length_m = tour.segments.front().length_m();
    tour.start = start;
  }

  sim::SimulationSettings sim_settings = loop_settings(field, drive_settings);
  LiveMissionSettings mission_settings;
  mission_settings.tour.turning_radius_m = plan.planner.turning_radius_m;
  mission_settings.tour.headings = plan.planner.headings;
  if (!field.obstacles.empty() || !field.boundary.empty())
    mission_settings.tour.free_space = std::make_shared<dtsp::FreeSpaceLengths>(planning_space(field, robot_radius_m));
  mission_settings.follower = sim_settings.follower;
  if (improve) {
    mission_settings.improve = improve->options;
    mission_settings.improve_every = improve->every;
  }
  mission_settings.improve_fine_headings = plan.refine_headings;
  mission_settings.wait_for_improvement = true;

  nmpc::NmpcController controller(model, drive_settings.nmpc);
  controller.set_tuning(drive_settings.tuning);
  LiveMission mission(controller, live.map.weeds, plan_of(live.first_plan), start, mission_settings);
  const Camera camera{discovery.sensor_range_m, discovery.field_of_view_rad};
  const std::vector<Point> region = coverage_region(field, live.map, camera);
  CoverageGrid coverage(region, coverage_cell_m(region, explore ? explore->cell_m : kCoverageCell_m));
  std::optional<Exploration> exploration;
  if (explore) {
    ExplorationSettings settings = *explore;
    settings.follower = sim_settings.follower;
    settings.follower.turning_radius_m = plan.planner.turning_radius_m;
    settings.free_space = mission_settings.tour.free_space;
    exploration.emplace(mission, controller, coverage, camera, std::move(settings));
  }
  nmpc::Driver& driver = exploration ? static_cast<nmpc::Driver&>(*exploration) : mission;

  // The camera, before each sample: hidden weeds that come into view are
  // added, false ones in view dropped.
  std::vector<char> revealed(live.map.hidden.size(), 0);
  const NearestConstraints nearest(field, controller, robot_radius_m);
  const double dt = controller.layout().dt_s;
  double t_s = 0.0;
  sim_settings.before_step = [&](std::span<const double> state) {
    live.beside_search.push_back(mission.search_under_way());
    if (nearest.needed()) nearest(state);
    if (!exploration) coverage.see({state[0], state[1], state[2]}, camera);  // an exploration marks its own
    for (std::size_t k = 0; k < live.map.hidden.size(); ++k) {
      const dtsp::Weed& w = field.weeds[live.map.hidden[k]];
      if (revealed[k] || !in_view(camera, state, w)) continue;
      revealed[k] = 1;
      try {
        mission.add_weed(w, t_s);  // its id: map.weeds.size() + live.added.size()
        live.added.push_back(live.map.hidden[k]);
      } catch (const std::invalid_argument&) {
        // Where the robot cannot stand (the planner refuses such weeds
        // too): seen, never visited, and so not counted as treated.
      }
    }
    for (std::size_t i = 0; i < live.map.weeds.size(); ++i)
      if (live.map.true_index[i] < 0 && mission.tour().contains(static_cast<int>(i)) &&
          in_view(camera, state, live.map.weeds[i]))
        mission.remove_weed(static_cast<int>(i), t_s);
  };
  sim_settings.after_step = [&](const sim::LogRow& row, int) { t_s = row.t_s + dt; };
  if (sim_settings.max_time_s <= 0.0) {
    // As for a fixed tour (drive.cpp), over the plan and a loop's worth of
    // driving for each weed that may still turn up.
    const double length_m = live.first_plan.tour.length_m + 10.0 * static_cast<double>(live.map.hidden.size());
    const double weeds = static_cast<double>(field.weeds.size() + live.map.weeds.size());
    sim_settings.max_time_s = length_m / 0.1 + weeds * (sim_settings.follower.dwell_s + 10.0) + 60.0;
    // And the exploration's budget, or a sweep of the whole region seeing
    // the camera's range to either side, at that crawl.
    if (explore) {
      const double cell_m = coverage_cell_m(region, explore->cell_m);
      const double sweep_m = coverage.cells() * cell_m * cell_m / std::max(2.0 * camera.range_m, 0.1);
      sim_settings.max_time_s += std::min(explore->budget_m, sweep_m) / 0.1;
    }
  }
  std::vector<double> initial(controller.layout().nx, 0.0);
  initial[0] = start.x_m, initial[1] = start.y_m, initial[2] = start.heading_rad;
  live.result = sim::simulate(controller, driver, initial, sim_settings);
  live.result.finished = live.result.finished && driver.done();
  live.seen_fraction = exploration ? exploration->coverage().seen_fraction() : coverage.seen_fraction();
  if (exploration) live.explored_m = exploration->explored_m(), live.exploration_legs = exploration->legs();

  live.log = mission.log();
  const int on_map = static_cast<int>(live.map.weeds.size());
  for (std::size_t k = 0; k < mission.visit_ids().size(); ++k) {
    const int id = mission.visit_ids()[k];
    const int index = id < on_map ? live.map.true_index[id] : live.added.at(static_cast<std::size_t>(id - on_map));
    live.visited_true.push_back(index);
    const nmpc::WeedVisit& v = live.result.visits[k];
    if (index < 0) ++live.false_visited;
    else if (!v.missed && v.final_error_m <= sim_settings.follower.position_tolerance_m) ++live.true_treated;
  }
  live.never_seen = static_cast<int>(std::count(revealed.begin(), revealed.end(), 0));
  live.result.weeds_total = static_cast<int>(field.weeds.size());
  return live;
}

}  // namespace rumex::mission
