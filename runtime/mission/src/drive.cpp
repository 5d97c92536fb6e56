#include "rumex/mission/drive.hpp"

#include "rumex/mission/half_planes.hpp"
#include "rumex/mission/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace rumex::mission {
namespace {

// How far from the robot the fence and polygon obstacles are given to the
// controller as half-planes: the horizon covers at most v_max N dt (1 m for
// the paper's model), and a margin keeps a feature in before it binds.
constexpr double kHalfPlaneReach_m = 2.0;

// The controller's slots hold the obstacles nearest to the robot: those
// within its horizon are the ones that matter. A polygon goes in as its
// circle only when the module has no half-planes to keep it out as itself.
void nearest_obstacles(const Field& field, std::span<const double> state, std::size_t slots, bool polygons_too,
                       std::vector<nmpc::Circle>& out) {
  out.clear();
  for (const Obstacle& o : field.obstacles)
    if (polygons_too || o.outline.empty()) out.push_back({o.center.x_m, o.center.y_m, o.radius_m});
  auto clearance = [&](const nmpc::Circle& c) { return std::hypot(c.x_m - state[0], c.y_m - state[1]) - c.radius_m; };
  if (out.size() > slots) {
    std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(slots), out.end(),
                      [&](const nmpc::Circle& a, const nmpc::Circle& b) { return clearance(a) < clearance(b); });
    out.resize(slots);
  }
}

double time_allowance_s(const std::vector<dubins::Path>& segments, double dwell_s) {
  double length = 0.0;
  for (const auto& s : segments) length += s.length_m();
  // The whole path at a crawl of 0.1 m/s (a fifth of full speed), plus dwell
  // and 10 s of settling per weed: a run that needs longer is stuck.
  return length / 0.1 + static_cast<double>(segments.size()) * (dwell_s + 10.0) + 60.0;
}

}  // namespace

NearestConstraints::NearestConstraints(const Field& field, nmpc::NmpcController& controller, double robot_radius_m)
    : field_(field),
      controller_(controller),
      fence_and_polygons_(field),
      slots_(static_cast<std::size_t>(controller.layout().obstacle_slots)),
      plane_slots_(static_cast<std::size_t>(controller.layout().half_plane_slots)),
      reach_m_(kHalfPlaneReach_m + robot_radius_m),
      planes_wanted_(plane_slots_ > 0 && !fence_and_polygons_.empty()) {}

bool NearestConstraints::needed() const { return !field_.obstacles.empty() || planes_wanted_; }

void NearestConstraints::operator()(std::span<const double> state) const {
  nearest_obstacles(field_, state, slots_, plane_slots_ == 0, circles_);
  controller_.set_obstacles(circles_);
  if (!planes_wanted_) return;
  fence_and_polygons_.nearest({state[0], state[1]}, reach_m_, plane_slots_, planes_);
  controller_.set_half_planes(planes_);
}

sim::SimulationSettings loop_settings(const Field& field, const DriveSettings& settings) {
  sim::SimulationSettings sim_settings = settings.simulation;
  // The follower's own paths keep a margin beyond the controller's clearance.
  constexpr double kFollowerMargin_m = 0.2;
  if (!field.obstacles.empty() || !field.boundary.empty())
    sim_settings.follower.keep_within =
        std::make_shared<freespace::FreeSpace>(field_shapes(field), settings.nmpc.robot_radius_m + kFollowerMargin_m);
  sim_settings.follower.detour_min_radius_m = settings.nmpc.robot_radius_m + kTightMargin_m;
  return sim_settings;
}

Drive drive_tour(const rumex_nlp& model, const Field& field, const Tour& tour, const DriveSettings& settings) {
  const std::size_t n = tour.stops.size();
  const int first = tour.closed() && settings.start ? static_cast<int>(entry_stop(tour.stops, *settings.start, settings.turning_radius_m)) : 0;
  const dubins::Pose start = tour.start ? *tour.start : settings.start.value_or(tour.stops[first]);
  for (const Obstacle& o : field.obstacles) {
    const double gap = std::hypot(start.x_m - o.center.x_m, start.y_m - o.center.y_m) - o.radius_m;
    if (gap < settings.nmpc.robot_radius_m)
      throw std::invalid_argument(fmt::format("start pose ({:.3f}, {:.3f}) is inside obstacle {} (clearance {:.3f} m "
                                              "< robot radius {:.3f} m)",
                                              start.x_m, start.y_m, o.name, gap, settings.nmpc.robot_radius_m));
  }

  Drive drive;
  // A leg ends on its weed; a detour's inner joints are via points.
  auto drive_leg = [&](const std::vector<dubins::Path>& paths, int weed) {
    for (std::size_t j = 0; j < paths.size(); ++j) {
      drive.segments.push_back(paths[j]);
      drive.weed_of_segment.push_back(j + 1 == paths.size() ? weed : -1);
    }
  };
  // Blocked legs without a detour (a tour made without the field, and the
  // way in from the start pose) get the one the planner would give them.
  Tour driven = tour;
  if (!tour.start) {
    driven.segments.push_back(dubins::shortest_path(start, tour.stops[first], settings.turning_radius_m));
    if (!driven.detours.empty()) driven.detours.emplace_back();
  }
  add_detours(field, settings.nmpc.robot_radius_m, settings.turning_radius_m, driven);
  if (tour.start) {  // an open path already starts at the robot
    for (std::size_t i = 0; i < tour.segments.size(); ++i) drive_leg(driven.leg(i), tour.order[i]);
  } else {
    drive_leg(driven.leg(n), tour.order[first]);
    const std::size_t legs = settings.closed ? n : n - 1;
    for (std::size_t k = 0; k < legs; ++k) {
      const std::size_t i = (first + k) % n;
      drive_leg(driven.leg(i), tour.order[(i + 1) % n]);
    }
  }

  nmpc::NmpcController controller(model, settings.nmpc);
  controller.set_tuning(settings.tuning);
  std::vector<double> initial(controller.layout().nx, 0.0);
  initial[0] = start.x_m, initial[1] = start.y_m, initial[2] = start.heading_rad;

  sim::SimulationSettings sim_settings = loop_settings(field, settings);
  for (int weed : drive.weed_of_segment) sim_settings.ends_on_weed.push_back(weed >= 0);
  if (sim_settings.max_time_s <= 0.0)
    sim_settings.max_time_s = time_allowance_s(drive.segments, sim_settings.follower.dwell_s);
  const NearestConstraints nearest(field, controller, settings.nmpc.robot_radius_m);
  if (nearest.needed()) sim_settings.before_step = [&](std::span<const double> state) { nearest(state); };
  double solve_s = 0.0;
  long solves = 0;
  if (settings.progress) {
    const int total = static_cast<int>(std::count(sim_settings.ends_on_weed.begin(), sim_settings.ends_on_weed.end(), true));
    sim_settings.after_step = [&, total](const sim::LogRow& row, int treated) {
      if (row.iterations > 0) solve_s += row.solve_time_s, ++solves;
      settings.progress({treated, total, row.t_s, solves ? 1e3 * solve_s / static_cast<double>(solves) : 0.0});
    };
  }
  drive.result = sim::simulate(controller, drive.segments, initial, sim_settings);
  return drive;
}

}  // namespace rumex::mission
