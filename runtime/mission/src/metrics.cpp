#include "rumex/mission/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "rumex/freespace/free_space.hpp"
#include "rumex/mission/geometry.hpp"
#include "rumex/nmpc/ocp_layout.hpp"

namespace rumex::mission {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

std::vector<double> parameter_or(const rumex_nlp& model, const nmpc::BlockRef& block, const std::vector<double>& given) {
  if (!given.empty()) return given;
  if (!block.present()) return {};
  return std::vector<double>(model.p_default + block.offset, model.p_default + block.offset + block.size);
}

}  // namespace

InputLimits input_limits(const rumex_nlp& model, const nmpc::Tuning& tuning) {
  const nmpc::OcpLayout layout = nmpc::resolve_layout(model);
  InputLimits limits;
  limits.lower.assign(model.x_lower + layout.u0.offset, model.x_lower + layout.u0.offset + layout.nu);
  limits.upper.assign(model.x_upper + layout.u0.offset, model.x_upper + layout.u0.offset + layout.nu);
  limits.du_max = parameter_or(model, layout.du_max, tuning.du_max);
  if (tuning.r_min_m) limits.r_min_m = *tuning.r_min_m;
  else if (layout.r_min.present()) limits.r_min_m = model.p_default[layout.r_min.offset];
  limits.turning_on_states = layout.nx >= 5;
  // The acceleration model's inputs have no rate rows: its box is the rate.
  if (limits.du_max.size() != static_cast<std::size_t>(layout.nu)) limits.du_max.clear();
  return limits;
}

int constraint_violations(const sim::SimulationResult& run, const InputLimits& limits, double tol) {
  int violations = 0;
  std::vector<double> before(limits.lower.size(), 0.0);
  for (const auto& row : run.log) {
    bool bad = false;
    for (std::size_t i = 0; i < row.input.size() && i < limits.lower.size(); ++i) {
      bad = bad || row.input[i] < limits.lower[i] - tol || row.input[i] > limits.upper[i] + tol;
      if (!limits.du_max.empty()) bad = bad || std::fabs(row.input[i] - before[i]) > limits.du_max[i] + tol;
    }
    if (limits.r_min_m > 0.0) {
      const double v = limits.turning_on_states ? row.state[3] : row.input[0];
      const double w = limits.turning_on_states ? row.state[4] : row.input[1];
      bad = bad || v < limits.r_min_m * std::fabs(w) - tol;
    }
    violations += bad ? 1 : 0;
    before = row.input;
  }
  return violations;
}

Metrics measure(const Field& field, const PlannedTour& planned, const FieldReference& reference, const Drive& drive,
                const InputLimits& limits, double position_tolerance_m, double robot_radius_m) {
  Metrics m;
  m.tour_length_m = planned.tour.length_m;
  for (const auto& s : drive.segments) m.drive_length_m += s.length_m();
  m.euclidean_tour_m = reference.euclidean_tour_m;
  m.lower_bound_m = reference.lower_bound_m;
  m.weeds_total = static_cast<int>(field.weeds.size());
  std::set<int> reached;
  for (const auto& v : drive.result.visits) {
    if (v.missed) continue;
    m.max_final_error_m = std::max(m.max_final_error_m.value_or(0.0), v.final_error_m);
    if (v.final_error_m <= position_tolerance_m) reached.insert(drive.weed_of_segment[v.segment]);
  }
  m.weeds_missed = drive.result.trouble.weeds_missed;
  m.trouble = drive.result.trouble;
  freespace::FieldShapes fence = field_shapes(field), obstacles = fence;
  fence.circles.clear(), fence.polygons.clear();
  obstacles.boundary.reset();
  const freespace::FreeSpace within_fence(fence, robot_radius_m), clear_of_obstacles(obstacles, robot_radius_m);
  for (const auto& row : drive.result.log) {
    const freespace::Point at{row.state[0], row.state[1]};
    if (fence.boundary && within_fence.clearance_m(at) < 0.0) ++m.samples_outside_fence;
    if (!field.obstacles.empty() && clear_of_obstacles.clearance_m(at) < 0.0) ++m.samples_in_obstacles;
  }
  m.weeds_reached = static_cast<int>(reached.size());
  std::vector<double> ms;
  for (const auto& row : drive.result.log)
    if (row.iterations > 0) ms.push_back(row.solve_time_s * 1e3);
  m.solve_median_ms = percentile(ms, 0.5);
  m.solve_p99_ms = percentile(ms, 0.99);
  m.constraint_violations = constraint_violations(drive.result, limits);
  m.solver_failures = drive.result.solver_failures;
  m.driven_length_m = drive.result.driven_length_m;
  m.sim_time_s = drive.result.log.empty() ? 0.0 : drive.result.log.back().t_s;
  m.finished = drive.result.finished;
  m.fence_breaches = static_cast<int>(planned.outside_fence.size());
  m.obstacle_crossings = static_cast<int>(planned.through_obstacles.size());
  return m;
}

}  // namespace rumex::mission
