// One NMPC step: parameters in, warm start shifted, Ipopt, fallback on failure.
#include "rumex/nmpc/nmpc_controller.hpp"
#include "rumex/nmpc/segment_parameters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rumex::nmpc {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Barrier parameter of a solve without a warm start. From Ipopt's default 0.1
// the filter line search was seen to cycle for 200 iterations from a robot at
// rest on a short segment; 1e-3 converged there in 22-30 iterations.
constexpr double kColdStartMuInit = 1e-3;
// The rescue attempts' barrier, whatever the settings chose for the first.
constexpr double kRescueMuInit = 1e-3;
// And their price of leaving the terminal band, per tolerance, where the
// tuning's is higher. Noise can leave the band reachable only just, with the
// robot at several limits at once: the hard-banded optimum is then a corner
// where the active rows are linearly dependent, and Ipopt cycles there from
// any start and barrier. At this price the pose may miss the band by
// millimetres instead, a regular problem; the next step solves the usual one.
constexpr double kRescueSlackWeight = 1.0;

bool iteration_failure(const nlp::SolveResult& r) {
  return r.status == nlp::SolveStatus::kMaxIterations || r.status == nlp::SolveStatus::kFailed;
}

void require_finite(std::span<const double> values, const char* what) {
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument(std::string("NMPC: ") + what + " is not finite");
}

// Moves blocks of `stride` `by` stages earlier: stage k takes stage k + by,
// the last stages keep the last one's values; elements after them stay.
void shift_stages(std::vector<double>& v, int first, int stride, int stages, int by) {
  for (int k = 0; k < stages; ++k)
    std::copy_n(v.begin() + first + std::min(k + by, stages - 1) * stride, stride, v.begin() + first + k * stride);
}

void write_parameters(const rumex_nlp& model, std::vector<double>& p, const BlockRef& block,
                      std::span<const double> values, const char* what) {
  if (!block.present()) throw std::invalid_argument(std::string("NMPC: model ") + model.name + " has no " + what);
  if (static_cast<int>(values.size()) != block.size)
    throw std::invalid_argument(std::string("NMPC: ") + what + " needs " + std::to_string(block.size) +
                                " values, got " + std::to_string(values.size()));
  require_finite(values, what);
  std::copy(values.begin(), values.end(), p.begin() + block.offset);
}

void write_tuning(const rumex_nlp& model, const OcpLayout& layout, const Tuning& t, std::vector<double>& p) {
  const auto write = [&](const BlockRef& block, std::span<const double> values, const char* what) {
    write_parameters(model, p, block, values, what);
  };
  if (!t.Q.empty()) write(layout.Q, t.Q, "Q");
  if (!t.R.empty()) write(layout.R, t.R, "R");
  if (t.q_s) write(layout.q_s, std::span(&*t.q_s, 1), "q_s");
  if (t.r_min_m) write(layout.r_min, std::span(&*t.r_min_m, 1), "r_min");
  if (!t.du_max.empty()) {
    for (double d : t.du_max)
      if (!(d > 0.0)) throw std::invalid_argument("NMPC: du_max must be positive");
    write(layout.du_max, t.du_max, "du_max");
  }
  if (!t.terminal_tolerance.empty()) {
    for (double d : t.terminal_tolerance)
      if (!(d > 0.0)) throw std::invalid_argument("NMPC: terminal tolerance must be positive");
    write(layout.terminal_tolerance, t.terminal_tolerance, "terminal_tolerance");
  }
  if (t.terminal_slack_weight) {
    if (!(*t.terminal_slack_weight > 0.0)) throw std::invalid_argument("NMPC: terminal slack weight must be positive");
    write(layout.terminal_slack_weight, std::span(&*t.terminal_slack_weight, 1), "terminal_slack_weight");
  }
  if (t.quadratic_weight) {
    if (!(*t.quadratic_weight >= 0.0)) throw std::invalid_argument("NMPC: quadratic weight must be >= 0");
    write(layout.quadratic_weight, std::span(&*t.quadratic_weight, 1), "quadratic_weight");
  }
  if (t.distance_weight) {
    if (!(*t.distance_weight >= 0.0)) throw std::invalid_argument("NMPC: distance weight must be >= 0");
    write(layout.distance_weight, std::span(&*t.distance_weight, 1), "distance_weight");
  }
  if (t.distance_smoothing_m) {
    if (!(*t.distance_smoothing_m > 0.0)) throw std::invalid_argument("NMPC: distance smoothing must be positive");
    write(layout.distance_smoothing, std::span(&*t.distance_smoothing_m, 1), "distance_smoothing");
  }
  if (t.progress_weight) {
    if (!(*t.progress_weight >= 0.0)) throw std::invalid_argument("NMPC: progress weight must be >= 0");
    write(layout.progress_weight, std::span(&*t.progress_weight, 1), "progress_weight");
  }
}

}  // namespace

nlp::IpoptOptions NmpcSettings::default_ipopt_options() {
  nlp::IpoptOptions o;
  o.max_iter = 200;
  o.tol = 1e-8;
  // A warm start sits close to the optimum: do not push it back into the interior.
  o.numeric_options = {{"warm_start_bound_push", 1e-9},
                       {"warm_start_bound_frac", 1e-9},
                       {"warm_start_slack_bound_push", 1e-9},
                       {"warm_start_slack_bound_frac", 1e-9},
                       {"warm_start_mult_bound_push", 1e-9}};
  return o;
}

NmpcController::NmpcController(const rumex_nlp& model, const NmpcSettings& settings)
    : model_(model),
      layout_(resolve_layout(model)),
      solver_(model, settings.ipopt),
      stepper_(model.ode ? std::optional<nlp::OdeStepper>(std::in_place, model) : std::nullopt),
      p_(model.p_default, model.p_default + model.np),
      last_input_(static_cast<std::size_t>(layout_.nu), 0.0),
      ode_input_(static_cast<std::size_t>(layout_.nu), 0.0),
      ode_rate_(static_cast<std::size_t>(layout_.nx), 0.0),
      ode_work_(static_cast<std::size_t>(std::max(model.work_size, 1)), 0.0),
      time_budget_s_(settings.time_budget_s),
      max_iterations_(settings.ipopt.max_iter),
      warm_start_mu_init_(settings.warm_start_mu_init),
      warm_start_duals_(settings.warm_start_duals),
      cold_start_mu_init_(settings.ipopt.numeric_options.count("mu_init") ? settings.ipopt.numeric_options.at("mu_init")
                                                                           : kColdStartMuInit) {
  solver_.set_time_budget(settings.time_budget_s);
  set_robot_radius(settings.robot_radius_m);
  warm_.x.resize(model.n);
  warm_.lambda_g.resize(model.m);
  warm_.z_lower.resize(model.n);
  warm_.z_upper.resize(model.n);
  // A robot's first control step must meet its deadline like every other.
  solver_.prepare();
}

void NmpcController::write_block(const BlockRef& block, std::span<const double> values, const char* what) {
  write_parameters(model_, p_, block, values, what);
}

void NmpcController::set_segment(const dubins::Path& segment, double robot_heading_rad) {
  segment_ = segment;
  segment_.start.heading_rad +=
      kTwoPi * std::round((robot_heading_rad - segment.start.heading_rad) / kTwoPi);
  write_block(layout_.segment, segment_parameters(segment_), "segment");
  segment_set_ = true;
  warm_valid_ = false;
  last_cut_.reset();
}

void NmpcController::set_obstacles(std::span<const Circle> obstacles) {
  if (static_cast<int>(obstacles.size()) > layout_.obstacle_slots)
    throw std::invalid_argument("NMPC: " + std::to_string(obstacles.size()) + " obstacles, but model " + model_.name +
                                " has " + std::to_string(layout_.obstacle_slots) + " slots");
  std::vector<double> values;
  for (int j = 0; j < layout_.obstacle_slots; ++j) {
    if (j < static_cast<int>(obstacles.size())) {
      const Circle& c = obstacles[j];
      if (!(c.radius_m >= 0.0)) throw std::invalid_argument("NMPC: obstacle radius must be >= 0");
      values.insert(values.end(), {c.x_m, c.y_m, c.radius_m, 1.0});
    } else {
      values.insert(values.end(), layout_.unused_obstacle.begin(), layout_.unused_obstacle.end());
    }
  }
  write_block(layout_.obstacles, values, "obstacles");
}

void NmpcController::set_half_planes(std::span<const HalfPlane> half_planes) {
  if (static_cast<int>(half_planes.size()) > layout_.half_plane_slots)
    throw std::invalid_argument("NMPC: " + std::to_string(half_planes.size()) + " half-planes, but model " +
                                model_.name + " has " + std::to_string(layout_.half_plane_slots) + " slots");
  if (layout_.half_plane_slots == 0) return;
  std::vector<double> values;
  for (int j = 0; j < layout_.half_plane_slots; ++j)
    values.insert(values.end(), layout_.unused_half_plane.begin(), layout_.unused_half_plane.end());
  for (std::size_t j = 0; j < half_planes.size(); ++j) {
    const HalfPlane& h = half_planes[j];
    if (!(std::fabs(std::hypot(h.normal_x, h.normal_y) - 1.0) < 1e-9))
      throw std::invalid_argument("NMPC: a half-plane's normal must have unit length");
    std::copy_n(std::array<double, 4>{h.normal_x, h.normal_y, h.offset_m, 1.0}.begin(), 4, values.begin() + 4 * j);
  }
  write_block(layout_.half_planes, values, "half_planes");
}

void NmpcController::set_robot_radius(double radius_m) {
  if (!(radius_m >= 0.0)) throw std::invalid_argument("NMPC: robot radius must be >= 0");
  write_block(layout_.robot_radius, std::span(&radius_m, 1), "robot_radius");
}

void NmpcController::set_speed_limit(double v_mps) {
  if (!(v_mps > 0.0)) throw std::invalid_argument("NMPC: a speed limit must be positive");
  const OcpLayout& l = layout_;
  if (l.speed_input >= 0)
    for (int k = 0; k < l.horizon; ++k) solver_.set_upper_bound(l.u(k) + l.speed_input, v_mps);
  if (l.speed_state >= 0)
    for (int k = 1; k <= l.horizon; ++k) solver_.set_upper_bound(l.x(k) + l.speed_state, v_mps);
}

double NmpcController::speed_step_mps() const {
  const OcpLayout& l = layout_;
  if (l.speed_input >= 0 && l.du_max.present()) return p_[l.du_max.offset + l.speed_input];
  if (l.speed_state >= 0 && l.acceleration_input >= 0)
    return -model_.x_lower[l.u(0) + l.acceleration_input] * l.dt_s;  // braking
  return INFINITY;
}

void NmpcController::set_tuning(const Tuning& t) { write_tuning(model_, layout_, t, p_); }

std::vector<double> tuned_parameters(const rumex_nlp& model, const Tuning& tuning) {
  std::vector<double> p(model.p_default, model.p_default + model.np);
  write_tuning(model, resolve_layout(model), tuning, p);
  return p;
}

void NmpcController::set_last_input(std::span<const double> input) {
  if (static_cast<int>(input.size()) != layout_.nu) throw std::invalid_argument("NMPC: last input has the wrong size");
  require_finite(input, "last input");
  last_input_.assign(input.begin(), input.end());
}

void NmpcController::shift_into_warm_start(const nlp::PrimalDual& from, int stages) {
  warm_ = from;
  const OcpLayout& l = layout_;
  for (auto* v : {&warm_.x, &warm_.z_lower, &warm_.z_upper})
    shift_stages(*v, l.u0.offset, l.stage_size, l.horizon, stages);
  shift_stages(warm_.lambda_g, 0, l.stage_rows, l.horizon, stages);
}

// Primal start without duals: the inputs as last applied (clamped to their
// bounds) held over the horizon and the states rolled out under them with the
// module's ODE, so that the shooting rows hold (a robot in motion "held still"
// starts them all violated); the reference where the last good solution left
// it on this segment, else at 0.
void NmpcController::prepare_start(std::span<const double> state) {
  const OcpLayout& l = layout_;
  std::vector<double> x(model_.n, 0.0);
  std::vector<double> at(state.begin(), state.end());
  for (int k = 0; k < l.horizon; ++k) {
    for (int i = 0; i < l.nu; ++i)
      x[l.u(k) + i] = std::clamp(last_input_[i], model_.x_lower[l.u(k) + i], solver_.upper_bounds()[l.u(k) + i]);
    if (stepper_) stepper_->step(at, std::span(x).subspan(l.u(k), l.nu), l.dt_s, 1, at);
    std::copy(at.begin(), at.end(), x.begin() + l.x(k + 1));
  }
  x[l.s.offset] = (warm_valid_ && last_good_) ? last_good_->x[l.s.offset] : 0.0;
  solver_.set_initial_point(x);
}

std::vector<double> NmpcController::braked_input() const {
  // The largest reduction every rate limit allows: c u with (1 - c)|u_i| <= du_i.
  double keep = 0.0;
  if (layout_.du_max.present())
    for (int i = 0; i < layout_.nu; ++i)
      if (last_input_[i] != 0.0)
        keep = std::max(keep, 1.0 - p_[layout_.du_max.offset + i] / std::fabs(last_input_[i]));
  std::vector<double> input = last_input_;
  for (double& u : input) u *= keep;
  return input;
}

void NmpcController::replay_last_prediction(std::span<const double> state, StepResult& out) const {
  const OcpLayout& l = layout_;
  out.predicted_states.assign(1, std::vector<double>(state.begin(), state.end()));
  const int k = steps_since_good_;
  // After a segment change the old prediction leads elsewhere, and past its
  // end there is none: brake.
  out.input = braked_input();
  if (!last_good_ || !warm_valid_ || k >= l.horizon) return;
  std::copy_n(last_good_->x.begin() + l.u(k), l.nu, out.input.begin());
  out.s = last_good_->x[l.s.offset];
  for (int j = k + 1; j <= l.horizon; ++j)
    out.predicted_states.emplace_back(last_good_->x.begin() + l.x(j), last_good_->x.begin() + l.x(j) + l.nx);
}

bool NmpcController::prediction_ends_at_rest() const { return last_good_ends_at_rest_; }

bool NmpcController::ends_at_rest(const nlp::PrimalDual& prediction) const {
  if (!model_.ode) return false;
  const OcpLayout& l = layout_;
  std::fill(ode_input_.begin(), ode_input_.end(), 0.0);
  model_.ode(prediction.x.data() + l.x(l.horizon), ode_input_.data(), ode_rate_.data(), ode_work_.data());
  return std::hypot(ode_rate_[0], ode_rate_[1]) < 1e-9;
}

StepResult NmpcController::hold(std::span<const double> state) {
  StepResult out;
  out.status = nlp::SolveStatus::kSolved;
  out.ipopt_status = "hold";
  ++steps_since_good_;
  replay_last_prediction(state, out);
  last_input_ = out.input;
  return out;
}

StepResult NmpcController::brake(std::span<const double> state) {
  StepResult out;
  out.status = nlp::SolveStatus::kSolved;
  out.ipopt_status = "brake";
  out.s = last_good_ && warm_valid_ ? last_good_->x[layout_.s.offset] : 0.0;
  out.input = braked_input();
  out.predicted_states.assign(1, std::vector<double>(state.begin(), state.end()));
  ++steps_since_good_;
  last_input_ = out.input;
  return out;
}

double NmpcController::deviation_from_prediction(std::span<const double> state) const {
  if (!last_good_ || !warm_valid_) return INFINITY;
  const int k = std::min(steps_since_good_ + 1, layout_.horizon);
  const double* predicted = last_good_->x.data() + layout_.x(k);
  return std::hypot(state[0] - predicted[0], state[1] - predicted[1]);
}

double NmpcController::ground_speed_mps(std::span<const double> state, std::span<const double> input) const {
  model_.ode(state.data(), input.data(), ode_rate_.data(), ode_work_.data());
  return std::hypot(ode_rate_[0], ode_rate_[1]);
}

void NmpcController::set_time_budget(double seconds) {
  if (std::isnan(seconds)) throw std::invalid_argument("NMPC: the time budget is not a number");
  time_budget_s_ = seconds;
  solver_.set_time_budget(seconds);
}

void NmpcController::set_iteration_budget(int iterations) {
  iteration_budget_ = iterations;
  solver_.set_iteration_budget(iterations);
}

void NmpcController::set_max_iterations(int iterations) {
  if (iterations < 0) throw std::invalid_argument("NMPC: the iteration limit must be >= 0");
  max_iterations_ = iterations;
  solver_.set_option("max_iter", iterations);
}

bool NmpcController::satisfies_constraints(const nlp::SolveResult& r) const {
  constexpr double kTolerance = 1e-6;  // rows are metres, radians or scaled to 1
  if (r.solution.x.size() != static_cast<std::size_t>(model_.n) || r.g.size() != static_cast<std::size_t>(model_.m))
    return false;
  for (int i = 0; i < model_.n; ++i)
    if (!(r.solution.x[i] >= model_.x_lower[i] - kTolerance && r.solution.x[i] <= model_.x_upper[i] + kTolerance))
      return false;
  for (int j = 0; j < model_.m; ++j)
    if (!(r.g[j] >= model_.g_lower[j] - kTolerance && r.g[j] <= model_.g_upper[j] + kTolerance)) return false;
  return true;
}

void NmpcController::start_from(const nlp::PrimalDual* previous, std::span<const double> state) {
  if (!previous) {
    prepare_start(state);
    solver_.set_option("mu_init", cold_start_mu_init_);
    return;
  }
  const bool resuming_cut = !(warm_valid_ && steps_since_good_ == 0);
  // The OCP does not depend on time (s is a decision variable): a robot
  // that stood still since a cut solve poses the same problem again, and
  // its iterate, unshifted, is where to go on from. A robot that moved
  // took one stage of a prediction.
  const bool stood_still = resuming_cut && ground_speed_mps(state, last_input_) == 0.0;
  shift_into_warm_start(*previous, stood_still ? 0 : 1);
  if (warm_start_duals_) {
    solver_.set_warm_start(warm_);
    // A cut solve resumes at its own barrier parameter: its iterate is
    // centred for that one, and a warm start at 1e-7 from it was seen to be
    // cut again and again (a whole approach of infeasible iterates from
    // rest at a segment's start, under a 2 ms budget).
    solver_.set_option("mu_init", resuming_cut ? std::max(warm_start_mu_init_, last_cut_mu_) : warm_start_mu_init_);
  } else {
    solver_.set_initial_point(warm_.x);
    solver_.set_option("mu_init", cold_start_mu_init_);
  }
}

// Ipopt's filter line search can cycle for all its iterations: from a robot
// at rest on a short segment (a cold start's barrier too large), and where
// noise left the terminal band reachable only just (see kRescueSlackWeight).
// Up to two more attempts in the same step, within what is left of its
// budgets and with the softer band: a cold start (the inputs held, the
// states rolled out) with a small starting barrier, then the first attempt's
// own start again. Each rescues cases the other does not.
nlp::SolveResult NmpcController::solve_again(const nlp::PrimalDual* previous, std::span<const double> state,
                                             const nlp::SolveResult& first) {
  const BlockRef& weight = layout_.terminal_slack_weight;
  const bool soften = weight.size > 0 && p_[weight.offset] > kRescueSlackWeight;
  if (soften) {
    std::vector<double> softened = p_;
    softened[weight.offset] = kRescueSlackWeight;
    solver_.set_parameters(softened);
  }
  nlp::SolveResult r = first;
  const int extra_before = extra_solves_;
  // (A cold first attempt is tried cold again only if something differs:
  // the same problem from the same start would fail the same way.)
  const bool cold_differs = previous || soften || cold_start_mu_init_ != kRescueMuInit;
  const bool warm_again = previous && soften;
  for (int attempt = 0; attempt < 2 && iteration_failure(r); ++attempt) {
    if (attempt == 0 ? !cold_differs : !warm_again) continue;
    // Both budgets are the step's, not each attempt's.
    const double left_s = time_budget_s_ - r.wall_time_s;
    if (time_budget_s_ > 0.0 && left_s <= 0.0) break;
    if (iteration_budget_ > 0 && r.iterations >= iteration_budget_) break;
    if (attempt == 0) {
      prepare_start(state);
      solver_.set_option("mu_init", kRescueMuInit);
    } else {
      start_from(previous, state);
    }
    if (time_budget_s_ > 0.0) solver_.set_time_budget(left_s);
    if (iteration_budget_ > 0) solver_.set_iteration_budget(iteration_budget_ - r.iterations);
    nlp::SolveResult next = solver_.solve();
    solver_.set_time_budget(time_budget_s_);
    solver_.set_iteration_budget(iteration_budget_);
    next.wall_time_s += r.wall_time_s;
    next.eval_time_s += r.eval_time_s;
    next.linear_solver_time_s += r.linear_solver_time_s;
    next.iterations += r.iterations;
    next.restoration_iterations += r.restoration_iterations;
    r = std::move(next);
    ++extra_solves_;
  }
  if (soften) solver_.set_parameters(p_);
  if (extra_solves_ > extra_before) ++second_attempts_;
  return r;
}

StepResult NmpcController::step(std::span<const double> state) {
  const OcpLayout& l = layout_;
  if (!segment_set_) throw std::logic_error("NMPC: step() before set_segment(): no reference to drive toward");
  if (static_cast<int>(state.size()) != l.nx) throw std::invalid_argument("NMPC: state has the wrong size");
  require_finite(state, "state");
  std::copy(state.begin(), state.end(), p_.begin() + l.x0.offset);
  std::copy(last_input_.begin(), last_input_.end(), p_.begin() + l.u_prev.offset);
  solver_.set_parameters(p_);

  // The freshest iterate of this segment: the last solve's, if it succeeded
  // or was only cut short by the budget; else a cold start.
  const nlp::PrimalDual* previous = warm_valid_ && steps_since_good_ == 0 ? &*last_good_
                                    : last_cut_                          ? &*last_cut_
                                                                         : nullptr;
  start_from(previous, state);
  nlp::SolveResult r = solver_.solve();
  if (iteration_failure(r) && max_iterations_ > 0) r = solve_again(previous, state, r);

  StepResult out;
  out.status = r.status;
  out.ipopt_status = r.ipopt_status;
  out.iterations = r.iterations;
  out.restoration_iterations = r.restoration_iterations;
  out.solve_time_s = r.wall_time_s;
  out.eval_time_s = r.eval_time_s;
  out.linear_solver_time_s = r.linear_solver_time_s;

  // Anytime: a solve cut by the deadline whose iterate already satisfies
  // every constraint is a feasible, if not optimal, prediction, as safe to
  // apply as a converged one and fresher than the last.
  const bool usable = r.success() || (r.status == nlp::SolveStatus::kTimeBudgetExceeded && satisfies_constraints(r));
  if (usable) {
    last_good_ = r.solution;
    last_good_ends_at_rest_ = ends_at_rest(*last_good_);
    steps_since_good_ = 0;
    warm_valid_ = true;
    last_cut_.reset();
  } else {
    ++failed_solves_;
    out.fallback = true;
    ++steps_since_good_;
    if (r.status == nlp::SolveStatus::kTimeBudgetExceeded) {
      last_cut_ = r.solution;
      last_cut_mu_ = r.barrier_mu;
    } else {
      last_cut_.reset();
    }
  }
  replay_last_prediction(state, out);
  if (last_good_ && warm_valid_ && steps_since_good_ < l.horizon) describe_terminal(*last_good_, out);
  last_input_ = out.input;
  return out;
}

void NmpcController::describe_terminal(const nlp::PrimalDual& prediction, StepResult& out) const {
  const OcpLayout& l = layout_;
  out.terminal_slack = 0.0;
  for (int i = 0; i < l.terminal_slack.size; ++i)
    out.terminal_slack = std::max(out.terminal_slack, prediction.x[l.terminal_slack.offset + i]);
  const double s = std::clamp(prediction.x[l.s.offset], 0.0, 1.0);
  const dubins::Pose reference = segment_.pose_at(s * segment_.length_m());
  const double* end = prediction.x.data() + l.x(l.horizon);
  out.terminal_distance_m = std::hypot(end[0] - reference.x_m, end[1] - reference.y_m);
}

}  // namespace rumex::nmpc
