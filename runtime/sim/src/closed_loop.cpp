// The closed loop: measure, control, integrate, log.
#include "rumex/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rumex::sim {

std::vector<double> integrate(const rumex_nlp& model, const std::vector<double>& state,
                              const std::vector<double>& input, double dt_s, int substeps) {
  const std::size_t nx = state.size();
  std::vector<double> work(std::max(model.work_size, 1)), x = state, k1(nx), k2(nx), k3(nx), k4(nx), tmp(nx);
  const double h = dt_s / substeps;
  auto f = [&](const std::vector<double>& at, std::vector<double>& out) {
    model.ode(at.data(), input.data(), out.data(), work.data());
  };
  for (int step = 0; step < substeps; ++step) {
    f(x, k1);
    for (std::size_t i = 0; i < nx; ++i) tmp[i] = x[i] + h / 2 * k1[i];
    f(tmp, k2);
    for (std::size_t i = 0; i < nx; ++i) tmp[i] = x[i] + h / 2 * k2[i];
    f(tmp, k3);
    for (std::size_t i = 0; i < nx; ++i) tmp[i] = x[i] + h * k3[i];
    f(tmp, k4);
    for (std::size_t i = 0; i < nx; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return x;
}

SimulationResult simulate(nmpc::NmpcController& controller, const std::vector<dubins::Path>& tour,
                          const std::vector<double>& initial_state, const SimulationSettings& settings) {
  const rumex_nlp& model = controller.model();
  const double dt = controller.layout().dt_s;
  if (static_cast<int>(initial_state.size()) != controller.layout().nx)
    throw std::invalid_argument("simulation: initial state has the wrong size");
  nmpc::TourFollower follower(controller, tour, settings.follower, settings.ends_on_weed);
  std::mt19937_64 rng(settings.plant.seed);
  std::normal_distribution<double> process(0.0, settings.plant.process_noise_std);
  std::normal_distribution<double> measurement(0.0, settings.plant.measurement_noise_std);

  SimulationResult result;
  result.weeds_total = settings.ends_on_weed.empty()
                           ? static_cast<int>(tour.size())
                           : static_cast<int>(std::count(settings.ends_on_weed.begin(), settings.ends_on_weed.end(), true));
  std::vector<double> state = initial_state;
  const auto steps = static_cast<long>(std::ceil(settings.max_time_s / dt));
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    std::vector<double> measured = state;
    if (settings.plant.measurement_noise_std > 0.0)
      for (double& v : measured) v += measurement(rng);
    if (settings.before_step) settings.before_step(measured);
    const auto out = follower.update(measured, t);

    LogRow row;
    row.t_s = t;
    row.state = state;
    row.input = out.step.input;
    row.s = out.step.s;
    row.segment = out.segment;
    row.phase = out.phase;
    row.solve_time_s = out.step.solve_time_s;
    row.eval_time_s = out.step.eval_time_s;
    row.linear_solver_time_s = out.step.linear_solver_time_s;
    row.iterations = out.step.iterations;
    row.status = out.step.ipopt_status;
    row.fallback = out.step.fallback;
    result.log.push_back(row);
    if (settings.after_step) settings.after_step(result.log.back(), static_cast<int>(follower.visits().size()));
    if (follower.done()) {
      result.finished = true;
      break;
    }

    std::vector<double> next = integrate(model, state, out.step.input, dt, settings.plant.rk4_substeps);
    if (settings.plant.process_noise_std > 0.0)
      for (double& v : next) v += process(rng);
    result.driven_length_m += std::hypot(next[0] - state[0], next[1] - state[1]);
    state = std::move(next);
  }
  result.visits = follower.visits();
  result.solver_failures = controller.failed_solves();
  return result;
}

}  // namespace rumex::sim
