#include "arguments.hpp"

#include <numbers>

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "fault_option.hpp"
#include "rumex/modules/registry.hpp"
#include "rumex/nmpc/ocp_layout.hpp"

namespace rumex::cli {

std::vector<std::string> drivable_models() {
  return modules::names_where([](const rumex_nlp& nlp) {
    try {
      (void)nmpc::resolve_layout(nlp);
      return true;
    } catch (const std::invalid_argument&) {
      return false;  // not an optimal-control module (e.g. hs071)
    }
  });
}

mission::Discovery discovery(const DiscoveryArgs& a) {
  mission::Discovery d;
  d.known_fraction = a.known_fraction.value_or(1.0);
  d.sensor_range_m = a.sensor_range_m;
  d.field_of_view_rad = a.field_of_view_deg * std::numbers::pi / 180.0;
  d.false_detections = a.false_detections;
  d.seed = a.seed;
  return d;
}

mission::PlanSettings plan_settings(const PlannerArgs& a) {
  mission::PlanSettings s;
  s.planner.turning_radius_m = a.radius_m;
  s.planner.headings = a.headings;
  s.planner.seed = a.seed;
  s.planner.rounds = a.rounds;
  s.planner.removal_rounds = a.removal_rounds;
  s.planner.population = a.population;
  s.planner.generations = a.generations;
  s.planner.time_limit_s = a.time_limit_s;
  s.refine_headings = a.refine;
  if (a.open) {
    if (a.start.empty()) throw std::invalid_argument("--open needs --start X,Y,HEADING: where the path begins");
    s.planner.open = dtsp::OpenEnds{{a.start[0], a.start[1], a.start[2]}, std::nullopt};
  }
  return s;
}

namespace {

// A list option's count against the model's block, so that the message names
// the option (the controller, later, knows only the block).
void check_count(const std::vector<double>& values, const nmpc::BlockRef& block, const char* option,
                 const std::string& model) {
  if (!values.empty() && static_cast<int>(values.size()) != block.size)
    throw std::invalid_argument(fmt::format("{}: model {} takes {} value{}, got {}", option, model, block.size,
                                            block.size == 1 ? "" : "s", values.size()));
}

}  // namespace

mission::DriveSettings drive_settings(const DriveArgs& d, const PlannerArgs& p) {
  const rumex_nlp& model = model_named(d.model);
  const nmpc::OcpLayout layout = nmpc::resolve_layout(model);
  check_count(d.Q, layout.Q, "--Q", d.model);
  check_count(d.R, layout.R, "--R", d.model);
  check_count(d.du_max, layout.du_max, "--du-max", d.model);
  if (d.r_min_m && !layout.r_min.present())
    throw std::invalid_argument(fmt::format("--r-min: model {} has no turning radius (no parameter r_min)", d.model));
  // The robot's own limit, checked before any planning: a plan tighter than
  // it leaves the controller failing solve after solve.
  const std::optional<double> r_min =
      d.r_min_m ? d.r_min_m : layout.r_min.present() ? std::optional(model.p_default[layout.r_min.offset]) : std::nullopt;
  if (r_min && p.radius_m < *r_min)
    throw std::invalid_argument(fmt::format("--radius {} m is tighter than the robot's minimum turning radius {} m "
                                            "({}): the controller could not follow the plan",
                                            p.radius_m, *r_min, d.r_min_m ? "--r-min" : "model " + d.model));
  mission::DriveSettings s;
  const std::vector<double>& start = !p.start.empty() ? p.start : d.start;
  if (!start.empty()) s.start = dubins::Pose{start[0], start[1], start[2]};
  s.closed = d.closed;
  s.turning_radius_m = p.radius_m;
  s.nmpc.robot_radius_m = d.robot_radius_m;
  s.nmpc.time_budget_s = d.time_budget_s;
  s.nmpc.ipopt.linear_solver = d.linear_solver;
  if (d.cost == "paper") s.tuning = nmpc::Tuning::paper_cost();
  s.tuning.r_min_m = d.r_min_m;  // unset: the module's default
  s.tuning.Q = d.Q;
  s.tuning.R = d.R;
  s.tuning.q_s = d.q_s;
  s.tuning.du_max = d.du_max;
  s.tuning.terminal_tolerance = d.terminal_tolerance;
  if (d.terminal_tolerance.empty() && d.process_noise > 0.0) {
    // A band far finer than what slip undoes every sample only makes the
    // solves harder: at slip 0.01 (1 cm a sample at full speed) the 1 mm
    // band left 10-15 solves per meadow run at Ipopt's iteration limit,
    // braking from full speed onto a weed the slip had moved closer; half the
    // slip per sample left none or one, and every weed still within 5 cm.
    const double band = std::max(1e-3, d.process_noise / 2);
    s.tuning.terminal_tolerance = {band, band};
  }
  s.tuning.quadratic_weight = d.quadratic_weight;
  if (d.distance_weight) s.tuning.distance_weight = d.distance_weight;
  if (d.progress_weight) s.tuning.progress_weight = d.progress_weight;
  s.tuning.distance_smoothing_m = d.distance_smoothing_m;
  s.simulation.follower.dwell_s = d.dwell_s;
  s.simulation.follower.position_tolerance_m = d.tolerance_m;
  s.simulation.follower.aim_tolerance_m = d.tolerance_m / 2;
  s.simulation.plant.process_noise_std = d.process_noise;
  s.simulation.plant.measurement_noise_std = d.measurement_noise;
  s.simulation.plant.seed = d.noise_seed;
  s.simulation.follower.turning_radius_m = p.radius_m;
  s.simulation.follower.max_tries = d.max_tries;
  if (d.process_noise > 0.0) {
    // Under slip an approach that ends on a turn of the plan's radius misses
    // about twice as often as one that ends straight (meadow, slip 0.01,
    // 2 cm fixes: 15 % against 8 % of first approaches), and a miss costs a
    // retry's loop of some 10 s. The slack buys straight finishes with path:
    // at slip 0.01 a metre did best of 0.25, 0.5, 1 and 1.5 m (2 cm fixes,
    // meadow seeds 1-9: 1.28, 1.263, 1.239 and 1.247 x the noise-free time,
    // 1.5 m with three seeds over 1.3 x; paddock seeds 1-5: 1.291 x at 0.5 m,
    // 1.224 x at 1 m; the small field's 20 seeds the same at 0.5 and 1 m, 1.5
    // m worse there), and less slip saves fewer retries, so the slack shrinks
    // with it (benchmarks/RESULTS.md). Without slip the plan is driven as it is.
    constexpr double kSlackPerSlip_m = 100.0;
    constexpr double kNearObstacleSpeedUnderSlip_mps = 0.25;
    s.simulation.follower.straight_finish_slack_m = kSlackPerSlip_m * d.process_noise;
    // Half speed within 0.2 m of the clearances: on the paddock at slip 0.01
    // / 2 cm fixes (9 seeds) the robot's disc went up to 5 cm into an ash
    // tree's clearance in 4 runs at full speed, none at half (driving time
    // +1.3 %; benchmarks/RESULTS.md).
    s.simulation.follower.near_obstacle_speed_mps = kNearObstacleSpeedUnderSlip_mps;
  }
  for (const std::string& fault : d.faults) s.simulation.faults.push_back(parse_fault(fault));
  const bool noisy = d.process_noise > 0.0 || d.measurement_noise > 0.0;
  if (d.estimator == "kalman" || (d.estimator == "auto" && noisy)) {
    // Tuned to the simulated noise; a filter needs some measurement noise.
    s.simulation.estimator.kind = estimation::EstimatorKind::kKalman;
    s.simulation.estimator.measurement_std = d.measurement_noise > 0.0 ? d.measurement_noise : 1e-3;
    s.simulation.estimator.process_std = d.process_noise;
  }
  s.simulation.max_time_s = d.max_time_s;
  return s;
}

const rumex_nlp& model_named(const std::string& name) {
  const rumex_nlp* nlp = modules::find(name);
  if (!nlp) throw std::invalid_argument("--model: this build has no module named '" + name + "'");
  return *nlp;
}

}  // namespace rumex::cli
