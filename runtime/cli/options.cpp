#include "options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rumex/dtsp/planner.hpp"

namespace rumex::cli {

namespace {

// A number's text within [lo, hi] (units in the message and in --help); also
// for integer options, whose text is converted after this check, so that
// 1e300 is refused here rather than overflowing the conversion.
CLI::Validator within(double lo, double hi, const std::string& unit) {
  const std::string range = fmt::format("[{:g}, {:g}]{}{}", lo, hi, unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double value = 0.0;
        const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) return "'" + shown + "' is not a number";
        } catch (const std::out_of_range&) {
          return "must be within " + range + ", got " + shown;
        } catch (const std::exception&) {
          return "'" + shown + "' is not a number";
        }
        if (!std::isfinite(value)) return "must be finite, got " + shown;
        if (!(value >= lo && value <= hi)) return "must be within " + range + ", got " + shown;
        return {};
      },
      "in " + range);
}

constexpr double kTwoPi = 6.283185307179586;

// A seed's text: decimal digits only, within 64 bits. CLI11 alone takes ''
// as 0 and -1 as 2^64 - 1, silently a seed the user did not mean.
CLI::Validator seed_text() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return "must be a whole number in [0, 2^64 - 1], got '" + shown + "'";
        try {
          (void)std::stoull(text);
        } catch (const std::out_of_range&) {
          return "must be a whole number in [0, 2^64 - 1], got " + shown;
        }
        return {};
      },
      "in [0, 2^64 - 1]");
}

}  // namespace

// The sane range of every numeric option: what a field robot could need, with
// room to spare. Beyond it a value is a typo or a unit mistake (degrees for
// radians, millimetres for metres), and some would overflow a conversion or
// make a run that never ends.
const CLI::Validator kRadius = within(0.01, 100.0, "m");
const CLI::Validator kSeed = seed_text();
const CLI::Validator kHeadings = within(1, 360, "headings");
const CLI::Validator kRounds = within(0, 1e7, "rounds");
const CLI::Validator kRemovalRounds = within(-1, 1e9, "rounds");
const CLI::Validator kPopulation = within(0, 1000, "tours");
const CLI::Validator kGenerations = within(1, 1e7, "generations");
const CLI::Validator kTimeLimit = within(0.001, 3600.0, "s");
const CLI::Validator kRefine = within(0, 720, "headings");
const CLI::Validator kStartPosition = within(-dtsp::kMaxCoordinate_m, dtsp::kMaxCoordinate_m, "m");
const CLI::Validator kHeading = within(-kTwoPi, kTwoPi, "rad");
const CLI::Validator kWeight = within(0.0, 1e6, "");
const CLI::Validator kOffsetWeight = within(0.0, 1e9, "");
const CLI::Validator kInputChange = within(1e-6, 10.0, "per sample (m/s, rad/s)");
const CLI::Validator kTerminalTolerance = within(1e-6, 1.0, "m, rad");
const CLI::Validator kRobotRadius = within(0.0, 10.0, "m");
const CLI::Validator kDwell = within(0.0, 3600.0, "s");
const CLI::Validator kReachTolerance = within(1e-4, 1.0, "m");
const CLI::Validator kNoise = within(0.0, 0.5, "m, rad");
const CLI::Validator kMaxTime = within(0.0, 1e6, "s");
const CLI::Validator kTimeBudget = within(0.0, 10.0, "s");
const CLI::Validator kTries = within(1, 100, "tries");

void add_planner_options(CLI::App& c, PlannerArgs& a) {
  c.add_option("--method", a.method,
               "Planner: coupled (the paper's), decoupled (Euclidean order + Alternating Algorithm), both "
               "(plan both, drive the coupled), euclidean (plan only), or exact (the coupled problem's optimum, "
               "up to about 16 weeds)")
      ->check(CLI::IsMember({"coupled", "decoupled", "both", "euclidean", "exact"}))
      ->capture_default_str();
  c.add_option("--radius", a.radius_m,
               "Turning radius of the plan, metres; at least --r-min, and best 10 % above it so the controller "
               "can recover from shortcuts")
      ->check(kRadius)
      ->capture_default_str();
  c.add_option("--headings", a.headings, "Candidate headings per weed (K) of the coupled search")
      ->check(kHeadings)
      ->capture_default_str();
  c.add_option("--seed", a.seed, "Seed of the coupled search (same seed, same tour)")->check(kSeed)->capture_default_str();
  c.add_option("--rounds", a.rounds, "The coupled search stops after this many rounds of double-bridge kicks (one per five weeds) in a row found nothing shorter (without --population)")
      ->check(kRounds)
      ->capture_default_str();
  c.add_option("--removal-rounds", a.removal_rounds,
               "Remove-and-reinsert rounds of the coupled search, before the kicks (-1: 100 per weed, at least 10000)")
      ->check(kRemovalRounds)
      ->capture_default_str();
  c.add_option("--population", a.population,
               "Tours the coupled search keeps and recombines instead of kicking one (0 or 1: one tour, ended by --rounds)")
      ->check(kPopulation)
      ->capture_default_str();
  c.add_option("--generations", a.generations,
               "With --population: the search ends after this many generations (one child each) in a row left its shortest tour as it was")
      ->check(kGenerations)
      ->capture_default_str();
  c.add_option("--time-limit", a.time_limit_s,
               "Seconds the whole plan may take, from reading the field to the written files (below what a field's set-up takes, that set-up's time: rumex says so)")
      ->check(kTimeLimit)
      ->capture_default_str();
  c.add_option("--refine", a.refine, "Re-choose the coupled (or exact) plan's headings from this many per weed (0: off)")
      ->check(kRefine)
      ->capture_default_str();
  add_start_option(c, a.start);
  c.add_flag("--open", a.open,
             "Plan an open path from --start that ends on the last weed, instead of the closed tour (the paper's)");
}

void add_start_option(CLI::App& c, std::vector<double>& start) {
  c.add_option("--start", start,
               "Robot's start pose X,Y,HEADING (metres, metres, radians, in the field's frame): within 200 m of the "
               "weeds and inside the fence, HEADING in [-2 pi, 2 pi]; default: on the tour's first weed")
      ->delimiter(',')
      ->expected(3)
      ->check(kStartPosition.application_index(0).description(""))
      ->check(kStartPosition.application_index(1).description(""))
      ->check(kHeading.application_index(2).description(""));
}

void add_discovery_options(CLI::App& c, DiscoveryArgs& a) {
  c.add_option("--known-fraction", a.known_fraction,
               "Drive a field known in part: the robot's map holds this seeded fraction of the weeds (the first "
               "always), and its camera reveals the others as they come into view; the tour is re-planned on the way")
      ->check(within(0.01, 1.0, ""));
  c.add_option("--sensor-range", a.sensor_range_m, "Camera range, metres: a weed is seen this close in front")
      ->check(within(0.0, 100.0, "m"))
      ->capture_default_str();
  c.add_option("--field-of-view", a.field_of_view_deg, "Camera field of view, degrees, centred on the heading")
      ->check(within(1.0, 360.0, "degrees"))
      ->capture_default_str();
  c.add_option("--false-detections", a.false_detections,
               "False weeds on the map per true weed (0.05: one in twenty); found absent when in view")
      ->check(within(0.0, 10.0, "per weed"))
      ->capture_default_str();
  c.add_option("--discovery-seed", a.seed, "Seed of the map: which weeds are known, where the false ones lie")
      ->check(kSeed)
      ->capture_default_str();
  CLI::Option* explore =
      c.add_flag("--explore", a.explore,
                 "With a field known in part: once the tour is empty, drive to look at the parts of the field (the "
                 "fence's inside) the camera never saw, and treat the weeds found there");
  c.add_option("--explore-budget", a.explore_budget_m, "With --explore: at most this much driving to look, metres")
      ->check(within(0.0, 1e6, "m"))
      ->needs(explore);
  c.add_option("--improve-rounds", a.improve_rounds,
               "With a field known in part: kick rounds of a coupled search on the second core that improves the rest "
               "of the tour at every weed (0: none)")
      ->check(within(0, 10000, "rounds"))
      ->capture_default_str();
  c.add_option("--improve-every", a.improve_every,
               "With --improve-rounds: start the search at every N-th weed only (2: legs alternate with and without "
               "it, and the summary's control-step times of the two compare)")
      ->check(within(1, 100000, "weeds"))
      ->capture_default_str();
}

void add_skip_option(CLI::App& c, PlannerArgs& a) {
  c.add_flag("--skip-unreachable", a.skip_unreachable,
             "Plan the weeds the robot can visit and list the others (outside the fence, in an obstacle, or out of "
             "reach of any forward path) in plan.json and on stderr, instead of refusing the field");
}

void add_drive_options(CLI::App& c, DriveArgs& a, bool with_start) {
  const std::vector<std::string> models = drivable_models();
  std::string listed;
  for (const std::string& m : models) listed += (listed.empty() ? "" : ", ") + m;
  c.add_option("--model", a.model,
               "Generated model to drive, one of this build's optimal-control modules: " + listed +
                   " (unicycle is the paper's)")
      ->check(CLI::IsMember(models))
      ->capture_default_str();
  if (with_start) add_start_option(c, a.start);
  c.add_flag("--closed", a.closed, "Drive the closing segment back to the first weed too");
  c.add_option("--r-min", a.r_min_m,
               "Minimum turning radius of the robot, metres (default: the model's r_min)")
      ->check(kRadius);
  c.add_option("--Q", a.Q, "State weights Q (x, y, heading), e.g. 0.1,0.1,0.01 (default: the paper's)")
      ->delimiter(',')
      ->check(kWeight);
  c.add_option("--R", a.R, "Input weights R, one per input of the model, e.g. 0.1,1.0 for the unicycle's v, omega (default: the model's)")->delimiter(',')->check(kWeight);
  c.add_option("--q-s", a.q_s, "Weight of the offset cost q_s (1 - s)^2 (default: the paper's 1e4)")->check(kOffsetWeight);
  c.add_option("--cost", a.cost,
               "Stage cost: brake-late (the paper's with a pull toward p(s) of constant strength: full speed, "
               "braking as late as the rate limits allow) or paper (the paper's quartic costs, which crawl onto "
               "every weed); --distance-weight and --progress-weight override either")
      ->check(CLI::IsMember({"brake-late", "paper"}))
      ->capture_default_str();
  c.add_option("--quadratic-weight", a.quadratic_weight,
               "Weight of the quadratic term beside the quartic costs (default 1e-3; 0: the paper's cost exactly)")
      ->check(kWeight);
  c.add_option("--distance-weight", a.distance_weight,
               "Weight of the distance pull toward p(s) on every stage (default 3 with --cost brake-late; 0: the "
               "paper's cost)")
      ->check(kWeight);
  c.add_option("--distance-smoothing", a.distance_smoothing_m,
               "Radius within which the distance pull is quadratic, metres (default 0.05)")
      ->check(kTerminalTolerance);
  c.add_option("--progress-weight", a.progress_weight,
               "Reward per metre of the segment left behind by s (default 100 with --cost brake-late; 0: the "
               "paper's offset cost)")
      ->check(kWeight);
  c.add_option("--du-max", a.du_max, "Largest input change per sample, e.g. 0.05,0.19 (m/s, rad/s)")
      ->delimiter(',')
      ->check(kInputChange);
  c.add_option("--terminal-tolerance", a.terminal_tolerance,
               "How closely the prediction must end on the reference: METRES,RADIANS (default 0.001,0.001, "
               "or half of --process-noise if more)")
      ->delimiter(',')
      ->expected(2)
      ->check(kTerminalTolerance);
  c.add_option("--robot-radius", a.robot_radius_m, "Robot radius for obstacle clearance, metres")
      ->check(kRobotRadius)
      ->capture_default_str();
  c.add_option("--dwell", a.dwell_s, "Time standing on each weed, seconds")
      ->check(kDwell)
      ->capture_default_str();
  c.add_option("--tolerance", a.tolerance_m, "A weed is reached within this distance, metres")
      ->check(kReachTolerance)
      ->capture_default_str();
  c.add_option("--process-noise", a.process_noise,
               "Wheel slip: standard deviation of each state's random step per 5 cm driven, m and rad (0: off; "
               "a robot that stands does not slip)")
      ->check(kNoise)
      ->capture_default_str();
  c.add_option("--measurement-noise", a.measurement_noise,
               "Measurement noise: standard deviation added to each measured state per sample, m and rad (0: off)")
      ->check(kNoise)
      ->capture_default_str();
  c.add_option("--estimator", a.estimator,
               "State estimate the controller sees: kalman (a Kalman filter over the model), none (the raw "
               "measurement), auto (kalman when there is noise)")
      ->check(CLI::IsMember({"auto", "kalman", "none"}))
      ->capture_default_str();
  c.add_option("--max-tries", a.max_tries, "Approaches per weed before it is reported missed")
      ->check(kTries)
      ->capture_default_str();
  c.add_option("--fault", a.faults,
               "A fault to drive through, KIND:FROM_S[:DURATION_S[:JUMP_M]] (dropout, non_finite, measurement_jump, "
               "pose_jump, solver_failure, solver_overrun; default 1 s, 0.5 m), or slow_solver:FROM_S[:DURATION_S"
               "[:ITERATIONS]] (every solve cut after ITERATIONS, default 4), repeatable");
  c.add_option("--noise-seed", a.noise_seed, "Seed of the noise")->check(kSeed)->capture_default_str();
  c.add_option("--max-time", a.max_time_s, "Stop the simulation after this, seconds (0: enough for the tour)")
      ->check(kMaxTime)
      ->capture_default_str();
  c.add_option("--time-budget", a.time_budget_s, "Wall-time budget per NMPC solve, seconds (0: none)")
      ->check(kTimeBudget)
      ->capture_default_str();
  c.add_option("--linear-solver", a.linear_solver, "Linear solver inside Ipopt: suitesparse (rumex's) or mumps")
      ->check(CLI::IsMember({"suitesparse", "mumps"}))
      ->capture_default_str();
}

void add_common_options(CLI::App& c, CommonArgs& a) {
  c.add_option("--out", a.out_dir, "Output folder: created, or replaced whole if empty or written by rumex (it holds .rumex-output); any other "
                 "folder is refused")->required();
  c.add_flag("--quiet", a.quiet, "No progress on stderr (it is off anyway when stderr is not a terminal)");
}

}  // namespace rumex::cli
