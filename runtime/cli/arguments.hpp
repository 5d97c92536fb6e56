// What the command line of `plan`, `simulate` and `run` holds once parsed,
// and the library settings it becomes. Free of the command-line library:
// the stages and the tests that build settings need not compile it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rumex/mission/drive.hpp"
#include "rumex/mission/live_drive.hpp"
#include "rumex/mission/plan.hpp"

namespace rumex::cli {

struct PlannerArgs {
  std::string method = "coupled";  // coupled | decoupled | both | euclidean | exact
  double radius_m = 0.55;
  int headings = 10;
  std::uint64_t seed = 1;
  int rounds = dtsp::PlanOptions{}.rounds;
  int removal_rounds = -1;
  int population = dtsp::PlanOptions{}.population;
  int generations = dtsp::PlanOptions{}.generations;
  // The whole plan's (every phase bounded, see stages.hpp): enough for a
  // field of a few hundred weeds among obstacles to finish its search by its
  // rounds (the bundled paddock's set-up alone, detours included, takes 8 s).
  double time_limit_s = 20.0;
  int refine = 80;
  std::vector<double> start;  // x, y, heading; empty: none
  bool open = false;          // an open path from start instead of the closed tour
  bool skip_unreachable = false;  // plan the weeds the robot can visit, list the rest (plan and run only)
};

struct DriveArgs {
  std::string model = "unicycle";
  std::vector<double> start;  // simulate only (run and plan take the planner's): x, y, heading
  bool closed = false;
  // Given: the robot's minimum turning radius for a model that has one (its
  // r_min parameter); not given: the model's own default.
  std::optional<double> r_min_m;
  std::vector<double> Q, R, du_max, terminal_tolerance;
  std::optional<double> q_s;
  std::string cost = "brake-late";  // brake-late | paper
  std::optional<double> quadratic_weight, distance_weight, distance_smoothing_m, progress_weight;
  double robot_radius_m = 0.3;
  double dwell_s = 1.0;
  double tolerance_m = 0.05;
  double process_noise = 0.0, measurement_noise = 0.0;
  std::string estimator = "auto";  // auto | kalman | none
  int max_tries = 3;
  std::vector<std::string> faults;  // --fault, see fault_option.hpp
  std::uint64_t noise_seed = 1;
  double max_time_s = 0.0;
  double time_budget_s = 0.1;
  std::string linear_solver = "suitesparse";
};

// `run` on a field the robot knows only in part (mission::Discovery).
struct DiscoveryArgs {
  std::optional<double> known_fraction;  // unset and no false detections: the whole field is known
  double sensor_range_m = 3.0;
  double field_of_view_deg = 120.0;
  double false_detections = 0.0;
  std::uint64_t seed = 1;
  // Kick rounds of the background search that improves the rest of the tour
  // at every weed (0: none); its remove-and-reinsert rounds are 20 per weed.
  int improve_rounds = 0;
  int improve_every = 1;  // a search at every improve_every-th weed
  // Once the tour is empty, drive to look at what the camera never saw
  // (mission::Exploration), for at most explore_budget_m (unset: no limit).
  bool explore = false;
  std::optional<double> explore_budget_m;
  bool enabled() const { return known_fraction.has_value() || false_detections > 0.0; }
};

mission::Discovery discovery(const DiscoveryArgs& args);

struct CommonArgs {
  std::string out_dir;
  bool quiet = false;
};

// Throws std::invalid_argument for --open without --start.
mission::PlanSettings plan_settings(const PlannerArgs& args);
// Throws std::invalid_argument for a plan radius below the model's minimum
// turning radius (--r-min, else the module's r_min default), and for --r-min
// given to a model without a turning radius.
mission::DriveSettings drive_settings(const DriveArgs& drive, const PlannerArgs& planner);
// The build's module of this name (rumex::modules); throws
// std::invalid_argument naming --model for another.
const rumex_nlp& model_named(const std::string& name);
// The modules --model accepts: those of the build that are optimal-control
// problems the controller can drive (nmpc::resolve_layout accepts them).
std::vector<std::string> drivable_models();

}  // namespace rumex::cli
