// The NMPC with an artificial reference (Ghorab & Lorenzen, Sec. "NMPC
// Algorithm"): at every sample, solve the generated OCP from the measured state
// toward p(s) on the current Dubins segment and return the first input.
//
// Built once: the Ipopt application, its options and every buffer are created
// in the constructor, and Ipopt's set-up of the problem's structure is done
// there too (IpoptSolver::prepare), so that the first step costs no more
// than the others. Each step warm-starts from the previous solution shifted
// by one stage (primal and dual). Anytime: a solve cut by its time budget is
// applied when its iterate satisfies every constraint, and otherwise it warm-
// starts the next sample. A solve that runs out of iterations is tried once
// more from a cold start. A failed solve
// never yields garbage: the
// controller applies the next input of the last good prediction, which
// satisfies every constraint, and after N failures in a row it brakes within
// the rate limits.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/nlp/ipopt_solver.hpp"
#include "rumex/nlp/ode_stepper.hpp"
#include "rumex/nmpc/ocp_layout.hpp"

namespace rumex::nmpc {

struct Circle {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.0;
};

// A line the robot's centre keeps to one side of, the robot's radius away:
// normal . position >= offset_m + robot radius. The normal (unit length)
// points into the free side. Linearised around the robot each step, e.g. the
// nearest point of a fence edge or of a polygon obstacle.
struct HalfPlane {
  double normal_x = 0.0;
  double normal_y = 0.0;
  double offset_m = 0.0;
};

// Parameters of the model's cost and limits. Empty fields keep the module's
// defaults (the paper's values for models/unicycle).
struct Tuning {
  std::vector<double> Q;       // state weights, one per pose component
  std::vector<double> R;       // input weights, one per input
  std::optional<double> q_s;   // offset-cost weight
  std::optional<double> r_min_m;
  std::vector<double> du_max;  // input change per sample, one per input
  // How closely x(N) must meet p(s): [position m, heading rad], both > 0
  // (default 1e-3, 1e-3; the paper's exact equality is the limit 0).
  std::vector<double> terminal_tolerance;
  // Price of missing that band, per tolerance (default 100): high enough that
  // the band is kept wherever it can be reached, so rarely worth changing.
  std::optional<double> terminal_slack_weight;
  // Weight of the quadratic term beside the quartic costs (default 1e-3; 0:
  // the paper's cost exactly).
  std::optional<double> quadratic_weight;
  // The distance pull w_d (sqrt(|pos - p(s)|^2 + d^2) - d) on every stage
  // (models/ocp/distance_pull.hpp): its weight (>= 0; the module's default is
  // 3, 0 is the paper's cost) and its smoothing radius d, metres (> 0;
  // default 0.05). It makes the robot drive at its limits and brake late
  // instead of crawling onto every weed (issue 17).
  std::optional<double> distance_weight;
  std::optional<double> distance_smoothing_m;
  // The reward w_p (1 - s) L per metre of the segment left (>= 0; default
  // 100, 0 the paper's offset cost), which keeps the pull from holding s
  // short of 1 on long segments.
  std::optional<double> progress_weight;

  // The paper's cost as rumex ran it before issue 17: the quartic stage and
  // offset costs with the small quadratic term, no distance pull and no
  // progress reward. Set quadratic_weight to 0 as well for the paper's cost
  // exactly.
  static Tuning paper_cost() {
    Tuning t;
    t.distance_weight = 0.0;
    t.progress_weight = 0.0;
    return t;
  }
};

// The module's parameter vector [np] with `tuning` applied over its
// defaults: what a controller set up with that tuning solves with, for a
// caller that evaluates the module's rows itself (e.g. checking a run's
// applied inputs against the model's own limits). Throws as set_tuning.
std::vector<double> tuned_parameters(const rumex_nlp& model, const Tuning& tuning);

struct NmpcSettings {
  nlp::IpoptOptions ipopt = default_ipopt_options();
  double time_budget_s = 0.1;  // per solve: the paper's sample time; <= 0: none
  double robot_radius_m = 0.3;
  // Barrier parameter a warm-started solve begins with. The previous solution
  // is nearly complementary; restarting at Ipopt's default 0.1 throws that away.
  double warm_start_mu_init = 1e-7;
  // Warm start with the shifted multipliers too (else the shifted primal only).
  bool warm_start_duals = true;

  // Options measured to suit warm-started NMPC (benchmarks/RESULTS.md).
  static nlp::IpoptOptions default_ipopt_options();
};

struct StepResult {
  std::vector<double> input;                          // [nu] to apply now
  double s = 0.0;                                     // s of the prediction used
  std::vector<std::vector<double>> predicted_states;  // x(0..N), x(0) the measurement
  nlp::SolveStatus status = nlp::SolveStatus::kFailed;
  std::string ipopt_status;
  int iterations = 0;
  int restoration_iterations = 0;  // of which in Ipopt's restoration phase
  double solve_time_s = 0.0;
  double eval_time_s = 0.0;  // of which in generated code
  double linear_solver_time_s = 0.0;  // and in the linear solver (ours only)
  bool fallback = false;     // true: the solve failed, `input` is from an earlier prediction
  // Where the prediction used ends against the reference: "converged, but
  // cannot reach p(s)" (a robot pushed off, a weed behind a forward-only
  // robot) against "on track". The largest slack of the terminal band, in
  // tolerances (0: x(N) within the band; 2: two tolerances beyond it), and
  // the distance from x(N) to p(s), metres. NaN when no prediction of this
  // segment is at hand (a fallback that brakes).
  double terminal_slack = NAN;
  double terminal_distance_m = NAN;
  bool reaches_reference(double slack_tolerance = 1e-3) const { return terminal_slack <= slack_tolerance; }
};

class NmpcController {
 public:
  // `model` must be an optimal-control module of models/ocp and outlive the controller.
  explicit NmpcController(const rumex_nlp& model, const NmpcSettings& settings = {});

  const OcpLayout& layout() const { return layout_; }
  const rumex_nlp& model() const { return model_; }

  // The segment to drive along. Its start heading is moved by a multiple of
  // 2 pi to the branch nearest `robot_heading_rad`, so that the heading
  // equality never fails by a whole turn. Clears the warm start.
  void set_segment(const dubins::Path& segment, double robot_heading_rad);
  const dubins::Path& segment() const { return segment_; }

  // At most layout().obstacle_slots circles; the others are disabled.
  void set_obstacles(std::span<const Circle> obstacles);
  // At most layout().half_plane_slots half-planes (normals of unit length,
  // else std::invalid_argument); the others are disabled. A module without
  // half-plane slots takes only an empty list.
  void set_half_planes(std::span<const HalfPlane> half_planes);
  void set_robot_radius(double radius_m);
  // Forward speed at most this (m/s) over the whole horizon from the next
  // step on, below the module's own bound: a robot nearing a stop it knows
  // only to within its localisation error comes in slower. Infinity lifts
  // it. On a model without a speed input or state it does nothing. Throws
  // std::invalid_argument for a limit that is NaN or not positive.
  void set_speed_limit(double v_mps);
  // The most the speed can fall in one sample (the rate limit's du_max, or
  // the acceleration bound times dt); infinity when the model has none.
  double speed_step_mps() const;
  void set_tuning(const Tuning& tuning);
  // The input applied before the next step (u(-1) of the rate limits).
  void set_last_input(std::span<const double> input);

  // One sample: solve from `state` [nx] and return the input to apply.
  // Throws std::logic_error before the first set_segment (there is nothing
  // to drive toward), std::invalid_argument for a state of the wrong size or
  // not finite.
  StepResult step(std::span<const double> state);

  // Go on without solving: the next input of the last prediction (which
  // ends at rest on p(s)), then zero. Used while stopping on a weed (and
  // dwelling, for a model that zero input does not stop), where a solve
  // would only chase measurement noise: a unicycle cannot correct a
  // millimetre of lateral offset at rest without a manoeuvre.
  StepResult hold(std::span<const double> state);
  // True if the last prediction, followed by zero input, stands still: its
  // final state has no speed of its own (the unicycle's does not; the
  // acceleration model's keeps its velocity states). Uses the model's ODE.
  bool prediction_ends_at_rest() const;

  // Brake without solving: the last applied input scaled toward zero as
  // fast as the rate limits allow (a scaled input keeps the box, which holds
  // zero, and v >= r_min |omega|, which is homogeneous). For a model that
  // zero input stops (the unicycle); used when the robot must stop and no
  // solve can be trusted, e.g. localisation lost.
  StepResult brake(std::span<const double> state);

  // How far (m) `state` is from where the last good prediction put the robot
  // at this sample: large when the robot was pushed off it. Infinite when no
  // prediction of this segment is at hand.
  double deviation_from_prediction(std::span<const double> state) const;
  // The ground speed (m/s) the model gives `state` [nx] under `input` [nu]:
  // "stopped" from what the robot commands, not from noisy positions.
  double ground_speed_mps(std::span<const double> state, std::span<const double> input) const;
  std::span<const double> last_input() const { return last_input_; }

  // Runtime knobs (also how faults are injected in simulation): the wall-time
  // budget per solve (<= 0: none) and Ipopt's iteration limit.
  void set_time_budget(double seconds);
  // Solves cut after this many iterations, as by the time budget (<= 0:
  // none; see nlp::IpoptSolver::set_iteration_budget).
  void set_iteration_budget(int iterations);
  void set_max_iterations(int iterations);
  double time_budget_s() const { return time_budget_s_; }
  // The module's parameter vector p the next solve uses: the tuning, the
  // segment, the obstacle and half-plane slots, x0 and u_prev as set.
  std::span<const double> parameters() const { return p_; }
  int max_iterations() const { return max_iterations_; }

  int failed_solves() const { return failed_solves_; }
  // Steps whose first solve ran out of iterations (or failed otherwise) and
  // that solved again within the same step's time and iteration budgets (a
  // cold start, then the first start again; both with a terminal band priced
  // at most 1 per tolerance); counted whether or not that succeeded
  // (failed_solves() counts those that did not). extra_solves(): the solves
  // those steps added, one or two each.
  int second_attempts() const { return second_attempts_; }
  int extra_solves() const { return extra_solves_; }

 private:
  void write_block(const BlockRef& block, std::span<const double> values, const char* what);
  void prepare_start(std::span<const double> state);
  void start_from(const nlp::PrimalDual* previous, std::span<const double> state);
  nlp::SolveResult solve_again(const nlp::PrimalDual* previous, std::span<const double> state,
                               const nlp::SolveResult& first);
  void shift_into_warm_start(const nlp::PrimalDual& from, int stages);
  bool ends_at_rest(const nlp::PrimalDual& prediction) const;
  // Every bound and row of the OCP holds at the solve's last iterate.
  bool satisfies_constraints(const nlp::SolveResult& r) const;
  // The last input scaled toward zero as fast as the rate limits allow.
  std::vector<double> braked_input() const;
  // Fills out.input and out.predicted_states from the last good prediction,
  // `steps_since_good_` samples after it was made (braking once used up).
  void replay_last_prediction(std::span<const double> state, StepResult& out) const;
  // Fills out.terminal_slack and out.terminal_distance_m from `prediction`.
  void describe_terminal(const nlp::PrimalDual& prediction, StepResult& out) const;

  const rumex_nlp& model_;
  OcpLayout layout_;
  nlp::IpoptSolver solver_;
  std::optional<nlp::OdeStepper> stepper_;  // for cold starts; none if the module has no ODE
  std::vector<double> p_;
  std::vector<double> last_input_;
  // Scratch for the model's ODE (ground speed, at-rest checks): sized once,
  // so that a step allocates nothing for them.
  mutable std::vector<double> ode_input_, ode_rate_, ode_work_;
  dubins::Path segment_;
  bool segment_set_ = false;

  nlp::PrimalDual warm_;                  // scratch for the shifted start
  std::optional<nlp::PrimalDual> last_good_;
  // A solve cut by the time budget stops near the optimum: its iterate is the
  // next sample's warm start (never applied: only last_good_ is).
  std::optional<nlp::PrimalDual> last_cut_;
  double last_cut_mu_ = 0.0;              // its barrier parameter
  bool last_good_ends_at_rest_ = false;   // decided once per good solve
  int steps_since_good_ = 0;
  bool warm_valid_ = false;               // last_good_ belongs to the current segment
  int failed_solves_ = 0;
  int second_attempts_ = 0;
  int iteration_budget_ = 0;
  int extra_solves_ = 0;
  double time_budget_s_;
  int max_iterations_;
  double warm_start_mu_init_;
  bool warm_start_duals_;
  double cold_start_mu_init_;
};

}  // namespace rumex::nmpc
