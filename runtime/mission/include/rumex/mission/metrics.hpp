// What a run achieved, in the terms a user checks: lengths, weeds, errors,
// solve times, and whether any applied input broke a limit of the model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rumex/mission/drive.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex_nlp.h"

namespace rumex::mission {

// The limits a run is checked against: the module itself, with the
// parameters of the tuning in effect; and, for figures and throughput, the
// input box and rate read from them.
struct InputLimits {
  const rumex_nlp* model = nullptr;
  std::vector<double> parameters;    // [np], nmpc::tuned_parameters
  std::vector<double> lower, upper;  // [nu] box
  std::vector<double> du_max;        // [nu] per sample, empty: no rate limit
};

InputLimits input_limits(const rumex_nlp& model, const nmpc::Tuning& tuning);

// Samples at which the applied input, or the state it leads to under the
// model's ODE, broke one of the model's own limits by more than tol: the
// module's first-stage rows evaluated on (state, input, the input before,
// that next state), all but
// the kinds that are about something else ("dynamics": the plant is not the
// prediction; "obstacle clearance" and "fence": measure() checks the true
// path against the whole field, the module sees the nearest shapes only),
// and the bounds of the first input and state. A module whose rows are
// unnamed (g_kinds NULL) is checked on its bounds alone.
int constraint_violations(const sim::SimulationResult& run, const InputLimits& limits, double tol = 1e-6);

// The q-quantile of `values` (q in [0, 1]) as one of them: the
// (floor(q n) + 1)-th smallest of n, the largest for q = 1; 0 for none. The
// one definition behind every median and p99 rumex reports (metrics.json,
// the re-planning log, the benchmarks).
double percentile(std::vector<double> values, double q);

struct Metrics {
  double tour_length_m = 0.0;  // the planned closed tour
  double drive_length_m = 0.0;  // the segments driven (lead-in and tour as driven)
  double euclidean_tour_m = 0.0;
  double lower_bound_m = 0.0;
  int weeds_total = 0;
  int weeds_reached = 0;        // distinct weeds treated within tolerance of their true position
  int weeds_missed = 0;         // given up by the follower after its tries
  std::optional<double> max_final_error_m;  // over treated weeds; none treated: empty
  double solve_median_ms = 0.0;
  double solve_p99_ms = 0.0;
  int constraint_violations = 0;
  int solver_failures = 0;
  double driven_length_m = 0.0;  // the robot's actual trajectory
  double sim_time_s = 0.0;
  bool finished = false;
  int fence_breaches = 0;        // stretches of the plan where the robot's disc crosses the boundary
  int obstacle_crossings = 0;    // stretches of the plan within an obstacle's clearance
  // The closed loop's true trajectory, sample by sample: the robot's disc
  // across the boundary (the centre closer to it than the radius, or
  // outside), or closer to an obstacle (its circle, or a polygon's own
  // outline) than the robot's radius.
  int samples_outside_fence = 0;
  int samples_in_obstacles = 0;
  sim::TroubleCounts trouble;
};

Metrics measure(const Field& field, const PlannedTour& planned, const FieldReference& reference, const Drive& drive,
                const InputLimits& limits, double position_tolerance_m, double robot_radius_m);

}  // namespace rumex::mission
