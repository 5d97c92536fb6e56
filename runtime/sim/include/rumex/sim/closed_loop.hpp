// Closed-loop simulation: the tour follower's inputs drive a plant that
// integrates the model's own ODE more finely than the controller predicts
// (RK4 with several substeps per sample), with optional seeded noise.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "rumex/nmpc/tour_follower.hpp"

namespace rumex::sim {

struct PlantSettings {
  int rk4_substeps = 10;                // per sample; the controller's model uses 1
  double process_noise_std = 0.0;       // added to each state after each sample (off by default)
  double measurement_noise_std = 0.0;   // added to the state the controller sees
  std::uint64_t seed = 1;
};

struct LogRow;

struct SimulationSettings {
  PlantSettings plant;
  nmpc::FollowerSettings follower;
  double max_time_s = 600.0;  // stop even if the tour is not done
  std::vector<bool> ends_on_weed;  // per segment (empty: all); see TourFollower
  // Called with the measured state before each sample's control step (e.g. to
  // give the controller the obstacles nearest to the robot).
  std::function<void(std::span<const double> measured_state)> before_step;
  // Called after each sample with its log row and the weeds treated so far.
  std::function<void(const LogRow& row, int weeds_treated)> after_step;
};

// One sample of the log.
struct LogRow {
  double t_s = 0.0;
  std::vector<double> state;  // true plant state at t_s
  std::vector<double> input;  // applied from t_s to t_s + dt
  double s = 0.0;
  int segment = 0;
  nmpc::Phase phase = nmpc::Phase::kDriving;
  double solve_time_s = 0.0;
  double eval_time_s = 0.0;
  double linear_solver_time_s = 0.0;
  int iterations = 0;
  std::string status;
  bool fallback = false;
};

struct SimulationResult {
  std::vector<LogRow> log;
  std::vector<nmpc::WeedVisit> visits;
  int weeds_total = 0;
  int solver_failures = 0;
  bool finished = false;  // every weed treated before max_time_s
  double driven_length_m = 0.0;
};

// Runs the tour from `initial_state` [nx]. The controller must be set up
// (tuning, obstacles); the follower is created here.
SimulationResult simulate(nmpc::NmpcController& controller, const std::vector<dubins::Path>& tour,
                          const std::vector<double>& initial_state, const SimulationSettings& settings = {});

// The plant alone: `state` after `dt_s` under the constant `input`.
std::vector<double> integrate(const rumex_nlp& model, const std::vector<double>& state,
                              const std::vector<double>& input, double dt_s, int substeps);

}  // namespace rumex::sim
