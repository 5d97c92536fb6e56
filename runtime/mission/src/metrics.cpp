#include "rumex/mission/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "rumex/freespace/free_space.hpp"
#include "rumex/mission/geometry.hpp"
#include "rumex/nlp/ode_stepper.hpp"
#include "rumex/nmpc/ocp_layout.hpp"

namespace rumex::mission {
namespace {

std::vector<double> parameter_or(const rumex_nlp& model, const nmpc::BlockRef& block, const std::vector<double>& given) {
  if (!given.empty()) return given;
  if (!block.present()) return {};
  return std::vector<double>(model.p_default + block.offset, model.p_default + block.offset + block.size);
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

InputLimits input_limits(const rumex_nlp& model, const nmpc::Tuning& tuning) {
  const nmpc::OcpLayout layout = nmpc::resolve_layout(model);
  InputLimits limits;
  limits.model = &model;
  limits.parameters = nmpc::tuned_parameters(model, tuning);
  limits.lower.assign(model.x_lower + layout.u0.offset, model.x_lower + layout.u0.offset + layout.nu);
  limits.upper.assign(model.x_upper + layout.u0.offset, model.x_upper + layout.u0.offset + layout.nu);
  limits.du_max = parameter_or(model, layout.du_max, tuning.du_max);
  // A model whose inputs have no rate rows (accelerations: their box is the rate).
  if (limits.du_max.size() != static_cast<std::size_t>(layout.nu)) limits.du_max.clear();
  return limits;
}

int constraint_violations(const sim::SimulationResult& run, const InputLimits& limits, double tol) {
  if (!limits.model) throw std::invalid_argument("constraint check: no model given");
  const rumex_nlp& model = *limits.model;
  const nmpc::OcpLayout layout = nmpc::resolve_layout(model);
  if (static_cast<int>(limits.parameters.size()) != model.np)
    throw std::invalid_argument("constraint check: the parameters do not fit the model");
  std::vector<bool> checked(static_cast<std::size_t>(layout.stage_rows), false);
  if (model.g_kinds)
    for (int j = 0; j < layout.stage_rows; ++j) {
      const std::string kind = model.g_kinds[j];
      checked[j] = kind != RUMEX_ROW_DYNAMICS && kind != RUMEX_ROW_OBSTACLE_CLEARANCE && kind != RUMEX_ROW_FENCE;
    }
  std::vector<double> x(model.x_init, model.x_init + model.n), p = limits.parameters;
  std::vector<double> g(static_cast<std::size_t>(model.m)), work(static_cast<std::size_t>(std::max(model.work_size, 1)));
  std::vector<double> before(static_cast<std::size_t>(layout.nu), 0.0);  // a run starts at rest
  // The state an input leads to is the model's (its ODE, as finely as the
  // simulated plant integrates it), not the next logged one: slip moved that
  // one, and the controller answers for its input, not for the ground.
  nlp::OdeStepper ode(model);
  const int substeps = sim::PlantSettings{}.rk4_substeps;
  std::vector<double> next(static_cast<std::size_t>(layout.nx));
  const auto outside = [tol](double value, double lower, double upper) {
    return !(value >= lower - tol && value <= upper + tol);
  };
  int violations = 0;
  for (std::size_t k = 0; k < run.log.size(); ++k) {
    const sim::LogRow& row = run.log[k];
    if (row.state.size() != static_cast<std::size_t>(layout.nx) || row.input.size() != static_cast<std::size_t>(layout.nu))
      throw std::invalid_argument("constraint check: a log row's state or input does not fit model " +
                                  std::string(model.name));
    ode.step(row.state, row.input, layout.dt_s, substeps, next);
    std::copy(row.input.begin(), row.input.end(), x.begin() + layout.u0.offset);
    std::copy(next.begin(), next.end(), x.begin() + layout.x1.offset);
    std::copy(row.state.begin(), row.state.end(), p.begin() + layout.x0.offset);
    std::copy(before.begin(), before.end(), p.begin() + layout.u_prev.offset);
    model.g(x.data(), p.data(), g.data(), work.data());
    bool bad = false;
    for (int j = 0; j < layout.stage_rows && !bad; ++j)
      bad = checked[j] && outside(g[j], model.g_lower[j], model.g_upper[j]);
    for (const nmpc::BlockRef& block : {layout.u0, layout.x1})
      for (int i = block.offset; i < block.offset + block.size && !bad; ++i)
        bad = outside(x[i], model.x_lower[i], model.x_upper[i]);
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
