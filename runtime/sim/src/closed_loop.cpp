// The closed loop: sense (with noise and faults), estimate, control,
// integrate (with slip), log.
#include "rumex/sim/closed_loop.hpp"

#include "rumex/nlp/ode_stepper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace rumex::sim {
namespace {

// Longer than any field a robot drives in one go, short enough that the
// number of samples stays a sane integer.
constexpr double kMaxSimulatedTime_s = 1e7;

void check_settings(const SimulationSettings& s) {
  const PlantSettings& p = s.plant;
  if (!(s.max_time_s >= 0.0 && s.max_time_s <= kMaxSimulatedTime_s))
    throw std::invalid_argument("simulation: max_time_s must be between 0 and 1e7 s");
  if (!(p.process_noise_std >= 0.0 && std::isfinite(p.process_noise_std)) ||
      !(p.measurement_noise_std >= 0.0 && std::isfinite(p.measurement_noise_std)) || !(p.slip_reference_m > 0.0))
    throw std::invalid_argument("simulation: noise must be finite and >= 0, the slip reference > 0");
  if (p.rk4_substeps < 1) throw std::invalid_argument("simulation: at least one RK4 substep per sample");
  if (!(s.max_dead_reckoning_s >= 0.0)) throw std::invalid_argument("simulation: max_dead_reckoning_s must be >= 0");
  for (const Fault& f : s.faults)
    if (!std::isfinite(f.from_s) || !(f.duration_s >= 0.0) || !std::isfinite(f.jump_m) || f.iterations < 1)
      throw std::invalid_argument(std::string("simulation: fault ") + to_string(f.kind) + " has a bad time or size");
}

// The solver's knobs while a solver fault is active, restored after.
class SolverFaults {
 public:
  explicit SolverFaults(nmpc::NmpcController& c) : c_(c), budget_(c.time_budget_s()), iterations_(c.max_iterations()) {}
  void apply(const std::vector<Fault>& faults, double t_s) {
    bool fail = false, overrun = false;
    int iteration_budget = 0;
    for (const Fault& f : faults) {
      fail = fail || (f.kind == FaultKind::kSolverFailure && f.active_at(t_s));
      overrun = overrun || (f.kind == FaultKind::kSolverOverrun && f.active_at(t_s));
      if (f.kind == FaultKind::kSlowSolver && f.active_at(t_s)) iteration_budget = f.iterations;
    }
    if (iteration_budget != iteration_budget_) c_.set_iteration_budget(iteration_budget);
    iteration_budget_ = iteration_budget;
    if (fail != failing_) c_.set_max_iterations(fail ? 0 : iterations_);
    // A budget no solve can meet: stopped after Ipopt's initialisation.
    if (overrun != overrunning_) c_.set_time_budget(overrun ? 1e-9 : budget_);
    failing_ = fail;
    overrunning_ = overrun;
  }

 private:
  nmpc::NmpcController& c_;
  double budget_;
  int iterations_;
  bool failing_ = false, overrunning_ = false;
  int iteration_budget_ = 0;
};

void count(const nmpc::TourFollower::Output& out, estimation::MeasurementUse use, TroubleCounts& c) {
  c.measurements_missing += use == estimation::MeasurementUse::kMissing;
  c.measurements_rejected += use == estimation::MeasurementUse::kRejected;
  c.estimator_resets += use == estimation::MeasurementUse::kReset;
  c.safe_stop_samples += out.event == nmpc::Event::kSafeStop;
  c.retries += out.event == nmpc::Event::kRetry;
  c.rejoins += out.event == nmpc::Event::kRejoin;
  c.weeds_missed += out.event == nmpc::Event::kMissed;
  if (out.step.status == nlp::SolveStatus::kTimeBudgetExceeded) ++c.solves_cut;
  else if (out.step.fallback) ++c.solves_failed;
}

}  // namespace

const char* to_string(estimation::MeasurementUse use) {
  switch (use) {
    case estimation::MeasurementUse::kFused: return "fused";
    case estimation::MeasurementUse::kMissing: return "missing";
    case estimation::MeasurementUse::kRejected: return "rejected";
    case estimation::MeasurementUse::kReset: return "reset";
  }
  return "";
}

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDropout: return "dropout";
    case FaultKind::kNonFinite: return "non_finite";
    case FaultKind::kMeasurementJump: return "measurement_jump";
    case FaultKind::kPoseJump: return "pose_jump";
    case FaultKind::kSolverFailure: return "solver_failure";
    case FaultKind::kSolverOverrun: return "solver_overrun";
    case FaultKind::kSlowSolver: return "slow_solver";
  }
  return "";
}

std::vector<double> integrate(const rumex_nlp& model, const std::vector<double>& state,
                              const std::vector<double>& input, double dt_s, int substeps) {
  std::vector<double> next(state.size());
  nlp::OdeStepper(model).step(state, input, dt_s, substeps, next);
  return next;
}

SimulationResult simulate(nmpc::NmpcController& controller, const std::vector<dubins::Path>& tour,
                          const std::vector<double>& initial_state, const SimulationSettings& settings) {
  check_settings(settings);
  nmpc::TourFollower follower(controller, tour, settings.follower, settings.ends_on_weed);
  SimulationResult result = simulate(controller, follower, initial_state, settings);
  result.weeds_total = settings.ends_on_weed.empty()
                           ? static_cast<int>(tour.size())
                           : static_cast<int>(std::count(settings.ends_on_weed.begin(), settings.ends_on_weed.end(), true));
  return result;
}

SimulationResult simulate(nmpc::NmpcController& controller, nmpc::Driver& driver,
                          const std::vector<double>& initial_state, const SimulationSettings& settings) {
  const rumex_nlp& model = controller.model();
  const double dt = controller.layout().dt_s;
  if (static_cast<int>(initial_state.size()) != controller.layout().nx)
    throw std::invalid_argument("simulation: initial state has the wrong size");
  check_settings(settings);
  estimation::StateEstimator estimator(model, dt, settings.estimator);
  estimator.reset(initial_state);
  SolverFaults solver_faults(controller);
  std::mt19937_64 rng(settings.plant.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const PlantSettings& plant = settings.plant;
  const auto nz = static_cast<std::size_t>(estimator.measured_states());
  std::vector<bool> jumped(settings.faults.size(), false);

  SimulationResult result;
  std::vector<double> state = initial_state, measured(nz);
  std::vector<double> true_final_error;  // per visit, at the end of its dwell
  const auto steps = static_cast<long>(std::ceil(settings.max_time_s / dt));
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    for (std::size_t k = 0; k < settings.faults.size(); ++k) {
      const Fault& f = settings.faults[k];
      if (f.kind != FaultKind::kPoseJump || jumped[k] || t < f.from_s) continue;
      state[0] += f.jump_m * std::cos(f.jump_direction_rad);
      state[1] += f.jump_m * std::sin(f.jump_direction_rad);
      jumped[k] = true;
    }

    std::copy_n(state.begin(), nz, measured.begin());
    if (plant.measurement_noise_std > 0.0)
      for (double& v : measured) v += plant.measurement_noise_std * unit(rng);
    for (const Fault& f : settings.faults) {
      if (!f.active_at(t)) continue;
      if (f.kind == FaultKind::kDropout || f.kind == FaultKind::kNonFinite)
        std::fill(measured.begin(), measured.end(), std::numeric_limits<double>::quiet_NaN());
      if (f.kind == FaultKind::kMeasurementJump) {
        measured[0] += f.jump_m * std::cos(f.jump_direction_rad);
        measured[1] += f.jump_m * std::sin(f.jump_direction_rad);
      }
    }
    const auto step_start = std::chrono::steady_clock::now();
    const estimation::MeasurementUse use = estimator.correct(measured);
    const std::vector<double> estimate(estimator.state().begin(), estimator.state().end());
    const bool trusted = estimator.seconds_since_measurement() <= settings.max_dead_reckoning_s + 1e-9;

    solver_faults.apply(settings.faults, t);
    if (settings.before_step) settings.before_step(estimate);
    const auto out = driver.update(estimate, t, trusted,
                                     settings.estimator.kind == estimation::EstimatorKind::kKalman
                                         ? estimator.position_std_m()
                                         : 0.0);
    const double step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    count(out, use, result.trouble);

    LogRow row;
    row.t_s = t;
    row.state = state;
    row.estimate = estimate;
    row.input = out.step.input;
    row.s = out.step.s;
    row.segment = out.segment;
    row.phase = out.phase;
    row.step_time_s = step_s;
    row.solve_time_s = out.step.solve_time_s;
    row.eval_time_s = out.step.eval_time_s;
    row.linear_solver_time_s = out.step.linear_solver_time_s;
    row.iterations = out.step.iterations;
    row.restoration_iterations = out.step.restoration_iterations;
    row.status = out.step.ipopt_status;
    row.fallback = out.step.fallback;
    row.measurement = use;
    row.event = out.event;
    result.log.push_back(row);
    // The driver judged the weed by its estimate; what counts is the truth.
    while (true_final_error.size() < driver.visits().size()) {
      const dubins::Pose weed = driver.visited_weed(true_final_error.size());
      true_final_error.push_back(std::hypot(state[0] - weed.x_m, state[1] - weed.y_m));
    }
    if (settings.after_step) settings.after_step(result.log.back(), static_cast<int>(driver.visits().size()));
    if (driver.done()) {
      result.finished = true;
      break;
    }

    std::vector<double> next = integrate(model, state, out.step.input, dt, plant.rk4_substeps);
    const double driven_m = std::hypot(next[0] - state[0], next[1] - state[1]);
    if (plant.process_noise_std > 0.0) {
      const double slip_std = plant.process_noise_std * std::sqrt(driven_m / plant.slip_reference_m);
      for (double& v : next) v += slip_std * unit(rng);
    }
    result.driven_length_m += std::hypot(next[0] - state[0], next[1] - state[1]);
    state = std::move(next);
    estimator.predict(out.step.input);
  }
  result.visits = driver.visits();
  result.trouble.detours = driver.detours_found();
  for (std::size_t k = 0; k < result.visits.size(); ++k) result.visits[k].final_error_m = true_final_error[k];
  result.solver_failures = controller.failed_solves();
  result.weeds_total = static_cast<int>(result.visits.size());
  return result;
}

}  // namespace rumex::sim
