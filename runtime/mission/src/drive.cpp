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

// A via pose beside `o`, level with the closest approach of `path`, on the
// side the path passes: `clearance` from the obstacle's edge.
dubins::Pose via_beside(const dubins::Path& path, const Obstacle& o, double clearance, bool other_side) {
  double best_s = 0.0, best_d = INFINITY;
  for (double s = 0.0; s <= path.length_m(); s += 0.05) {
    const dubins::Pose p = path.pose_at(s);
    const double d = std::hypot(p.x_m - o.center.x_m, p.y_m - o.center.y_m);
    if (d < best_d) best_d = d, best_s = s;
  }
  const dubins::Pose p = path.pose_at(best_s);
  double nx = p.x_m - o.center.x_m, ny = p.y_m - o.center.y_m;
  const double norm = std::hypot(nx, ny);
  if (norm < 1e-6) nx = -std::sin(p.heading_rad), ny = std::cos(p.heading_rad);  // dead centre: go left
  else nx /= norm, ny /= norm;
  if (other_side) nx = -nx, ny = -ny;
  const double r = o.radius_m + clearance;
  return {o.center.x_m + r * nx, o.center.y_m + r * ny, p.heading_rad};
}

bool clear_of_all(const dubins::Path& path, const Field& field, double robot_radius_m) {
  for (const Obstacle& o : field.obstacles)
    if (!stretches_within({path}, o, robot_radius_m).empty()) return false;
  return true;
}

// Obstacles on the path: the planner knows none, and with the terminal
// condition on p(s) the controller cannot jump the reference past one. So a
// segment that comes within the robot's radius of an obstacle is split at a
// via point beside it, which the follower passes without stopping.
void detour_obstacles(const Field& field, double robot_radius_m, double rho, Drive& drive) {
  Drive out;
  for (std::size_t k = 0; k < drive.segments.size(); ++k) {
    const dubins::Path& segment = drive.segments[k];
    const Obstacle* blocking = nullptr;
    for (const Obstacle& o : field.obstacles)
      if (!stretches_within({segment}, o, robot_radius_m).empty()) blocking = &o;
    bool replaced = false;
    if (blocking) {
      for (double margin : {0.5, 1.0, 1.5}) {  // beyond the robot's radius
        for (bool other_side : {false, true}) {
          const dubins::Pose via = via_beside(segment, *blocking, robot_radius_m + margin, other_side);
          const dubins::Path to_via = dubins::shortest_path(segment.pose_at(0.0), via, rho);
          const dubins::Path onward = dubins::shortest_path(via, segment.end(), rho);
          if (!clear_of_all(to_via, field, robot_radius_m) || !clear_of_all(onward, field, robot_radius_m)) continue;
          out.segments.push_back(to_via);
          out.weed_of_segment.push_back(-1);
          out.segments.push_back(onward);
          out.weed_of_segment.push_back(drive.weed_of_segment[k]);
          replaced = true;
          break;
        }
        if (replaced) break;
      }
    }
    if (!replaced) {  // clear, or no detour found: the controller stops safely in front
      out.segments.push_back(segment);
      out.weed_of_segment.push_back(drive.weed_of_segment[k]);
    }
  }
  drive.segments = std::move(out.segments);
  drive.weed_of_segment = std::move(out.weed_of_segment);
}

double time_allowance_s(const std::vector<dubins::Path>& segments, double dwell_s) {
  double length = 0.0;
  for (const auto& s : segments) length += s.length_m();
  // The whole path at a crawl of 0.1 m/s (a fifth of full speed), plus dwell
  // and 10 s of settling per weed: a run that needs longer is stuck.
  return length / 0.1 + static_cast<double>(segments.size()) * (dwell_s + 10.0) + 60.0;
}

}  // namespace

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
  auto drive_leg = [&](std::size_t i, int weed) {
    const std::vector<dubins::Path> paths = tour.leg(i);
    for (std::size_t j = 0; j < paths.size(); ++j) {
      drive.segments.push_back(paths[j]);
      drive.weed_of_segment.push_back(j + 1 == paths.size() ? weed : -1);
    }
  };
  if (tour.start) {  // an open path already starts at the robot
    for (std::size_t i = 0; i < tour.segments.size(); ++i) drive_leg(i, tour.order[i]);
  } else {
    drive.segments.push_back(dubins::shortest_path(start, tour.stops[first], settings.turning_radius_m));
    drive.weed_of_segment.push_back(tour.order[first]);
    const std::size_t legs = settings.closed ? n : n - 1;
    for (std::size_t k = 0; k < legs; ++k) {
      const std::size_t i = (first + k) % n;
      drive_leg(i, tour.order[(i + 1) % n]);
    }
  }

  detour_obstacles(field, settings.nmpc.robot_radius_m, settings.turning_radius_m, drive);

  nmpc::NmpcController controller(model, settings.nmpc);
  controller.set_tuning(settings.tuning);
  std::vector<double> initial(controller.layout().nx, 0.0);
  initial[0] = start.x_m, initial[1] = start.y_m, initial[2] = start.heading_rad;

  sim::SimulationSettings sim_settings = settings.simulation;
  // The follower's own paths keep a margin beyond the controller's clearance.
  constexpr double kFollowerMargin_m = 0.2;
  if (!field.obstacles.empty() || !field.boundary.empty())
    sim_settings.follower.keep_within =
        std::make_shared<freespace::FreeSpace>(field_shapes(field), settings.nmpc.robot_radius_m + kFollowerMargin_m);
  for (int weed : drive.weed_of_segment) sim_settings.ends_on_weed.push_back(weed >= 0);
  if (sim_settings.max_time_s <= 0.0)
    sim_settings.max_time_s = time_allowance_s(drive.segments, sim_settings.follower.dwell_s);
  std::vector<nmpc::Circle> circles;
  std::vector<nmpc::HalfPlane> planes;
  const auto slots = static_cast<std::size_t>(controller.layout().obstacle_slots);
  const auto plane_slots = static_cast<std::size_t>(controller.layout().half_plane_slots);
  const HalfPlaneSource fence_and_polygons(field);
  // Within the horizon's reach (some metres at walking pace) a feature can bind.
  const double reach_m = kHalfPlaneReach_m + settings.nmpc.robot_radius_m;
  const bool planes_wanted = plane_slots > 0 && !fence_and_polygons.empty();
  if (!field.obstacles.empty() || planes_wanted) {
    sim_settings.before_step = [&](std::span<const double> state) {
      nearest_obstacles(field, state, slots, plane_slots == 0, circles);
      controller.set_obstacles(circles);
      if (!planes_wanted) return;
      fence_and_polygons.nearest({state[0], state[1]}, reach_m, plane_slots, planes);
      controller.set_half_planes(planes);
    };
  }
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
