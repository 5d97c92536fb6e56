// Closed-loop simulation: the tour follower's inputs drive a plant that
// integrates the model's own ODE more finely than the controller predicts
// (RK4 with several substeps per sample), with seeded wheel slip, measurement
// noise and faults, and a state estimator between the sensors and the
// controller, as on a robot.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "rumex/estimation/state_estimator.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "rumex/sim/faults.hpp"

namespace rumex::sim {

struct PlantSettings {
  int rk4_substeps = 10;  // per sample; the controller's model uses 1
  // Wheel slip: after each sample every state takes a random step of std
  // process_noise_std * sqrt(driven / slip_reference_m), driven being the
  // distance the sample moved the robot. Its variance grows with distance,
  // as slip does, and a robot that stands does not slip. At full speed
  // (0.5 m/s for 0.1 s: 5 cm) a sample's step has the std itself (m, rad).
  double process_noise_std = 0.0;
  double slip_reference_m = 0.05;
  double measurement_noise_std = 0.0;  // white, on each measured state (m, rad)
  std::uint64_t seed = 1;
};

struct LogRow;

struct SimulationSettings {
  PlantSettings plant;
  nmpc::FollowerSettings follower;
  // Between the sensors and the controller. The default passes the
  // measurement through (dead-reckoning only through dropouts); a Kalman
  // filter is what a noisy robot wants.
  estimation::EstimatorSettings estimator{.kind = estimation::EstimatorKind::kPassThrough};
  // With no measurement fused for longer than this, the state is not trusted
  // and the robot brakes until one is.
  double max_dead_reckoning_s = 1.0;
  std::vector<Fault> faults;
  double max_time_s = 600.0;  // stop even if the tour is not done (finite, at most 1e7 s)
  std::vector<bool> ends_on_weed;  // per segment (empty: all); see TourFollower
  // Called with the estimated state before each sample's control step (e.g.
  // to give the controller the obstacles nearest to the robot).
  std::function<void(std::span<const double> estimated_state)> before_step;
  // Called after each sample with its log row and the weeds treated so far.
  std::function<void(const LogRow& row, int weeds_treated)> after_step;
};

// One sample of the log.
struct LogRow {
  double t_s = 0.0;
  std::vector<double> state;     // true plant state at t_s
  std::vector<double> estimate;  // what the controller used
  std::vector<double> input;     // applied from t_s to t_s + dt
  double s = 0.0;
  int segment = 0;
  nmpc::Phase phase = nmpc::Phase::kDriving;
  double step_time_s = 0.0;   // wall time of the whole control step (estimate to input)
  double solve_time_s = 0.0;
  double eval_time_s = 0.0;
  double linear_solver_time_s = 0.0;
  int iterations = 0;
  int restoration_iterations = 0;
  std::string status;
  bool fallback = false;
  estimation::MeasurementUse measurement = estimation::MeasurementUse::kFused;
  nmpc::Event event = nmpc::Event::kNone;
};
const char* to_string(estimation::MeasurementUse use);

// How often each kind of trouble came up in a run.
struct TroubleCounts {
  int measurements_missing = 0;   // dropped or not finite
  int measurements_rejected = 0;  // by the estimator's outlier gate
  int estimator_resets = 0;       // gave in to a run of rejected measurements
  int safe_stop_samples = 0;      // braking without a trusted state
  int solves_failed = 0;          // Ipopt failed (not the deadline)
  int solves_cut = 0;             // stopped by the time budget (applied if feasible, else the last prediction)
  int retries = 0;                // approaches repeated
  int rejoins = 0;                // paths re-planned after a push or the solver giving up
  int detours = 0;                // of those and the retries, driven round an obstacle (the follower's own detours)
  int weeds_missed = 0;           // given up after the tries
};

struct SimulationResult {
  std::vector<LogRow> log;
  // Per weed, treated or missed; final_error_m is the true distance to the
  // weed at the end of the dwell (the follower only knew its estimate).
  std::vector<nmpc::WeedVisit> visits;
  int weeds_total = 0;
  int solver_failures = 0;  // every unsuccessful solve, cut or failed
  TroubleCounts trouble;
  bool finished = false;  // every weed treated before max_time_s
  double driven_length_m = 0.0;
};

// Runs the tour from `initial_state` [nx], which the estimator starts from.
// The controller must be set up (tuning, obstacles); the follower is created
// here. Throws std::invalid_argument for settings out of range.
SimulationResult simulate(nmpc::NmpcController& controller, const std::vector<dubins::Path>& tour,
                          const std::vector<double>& initial_state, const SimulationSettings& settings = {});

// The same loop around any driver (mission::LiveMission: a tour that
// changes on the way), which must drive `controller`. settings.follower and
// settings.ends_on_weed are the driver's business and not read here;
// weeds_total is the visits made (a caller that knows the field's count
// sets it, as mission::drive_live does).
SimulationResult simulate(nmpc::NmpcController& controller, nmpc::Driver& driver,
                          const std::vector<double>& initial_state, const SimulationSettings& settings);

// The plant alone: `state` after `dt_s` under the constant `input`.
std::vector<double> integrate(const rumex_nlp& model, const std::vector<double>& state,
                              const std::vector<double>& input, double dt_s, int substeps);

}  // namespace rumex::sim
