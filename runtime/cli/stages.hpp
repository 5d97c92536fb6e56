// The steps the subcommands share: plan a field, drive a tour, and the files
// and the summary each step produces.
#pragma once

#include <chrono>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "output_folder.hpp"
#include "progress.hpp"
#include "reachable_weeds.hpp"
#include "rumex/io/field_file.hpp"
#include "rumex/mission/metrics.hpp"
#include "rumex/mission/throughput.hpp"

namespace rumex::cli {

struct PlanStage {
  std::string field_path;
  io::LoadedField loaded;  // the weeds planned and driven: the input's but the skipped
  ChosenWeeds chosen;      // which of the input's weeds they are
  mission::FieldReference reference;
  std::vector<mission::PlannedTour> tours;  // tours[0] is the one to drive
  // --time-limit bounds the whole of `rumex plan`: every phase ends by
  // `deadline` (the outputs' share of the limit left for them), or reports
  // in `phases` that it could not (a set-up that alone takes longer).
  std::chrono::steady_clock::time_point started, deadline;
  std::vector<dtsp::PhaseSeconds> phases;  // up to the planned tours; add_plan_files adds its own
};

// Shares of --time-limit kept for what comes after the search: the turning
// bound, the heading refinement, and the files and figures (PNG rendering
// included). The Held-Karp bound's ascent stops after its own share.
inline constexpr double kTurningBoundShare = 0.05;
// Beyond this many weeds the turning bound's lengths alone outlast its share
// of the default limit (2000 weeds: 2-3 s), so none is kept for it: it runs
// in what the search leaves, if anything.
inline constexpr std::size_t kTurningBoundShareUpTo = 1000;
inline constexpr double kRefineShare = 0.15;
inline constexpr double kOutputShare = 0.10;
inline constexpr double kBoundShare = 0.10;

// Refuses the weeds the robot cannot visit (reachable_field), or with
// args.skip_unreachable plans the rest.
PlanStage plan_stage(const std::string& field_path, const PlannerArgs& args, double robot_radius_m,
                     Progress& progress);

// A stage for a tour read from tour.csv (for `simulate`).
PlanStage read_tour_stage(const std::string& tour_path, const std::string& field_path, const PlannerArgs& args,
                          double robot_radius_m);

// Seconds from now until `t` (negative once past).
double seconds_left(std::chrono::steady_clock::time_point t);

// After `rumex plan` wrote its files: a warning on `err` if the whole took
// more than 10 % over the limit, naming what the set-up took (the phases
// that do not shrink with the limit): the floor below which the limit
// cannot be kept on this field.
void warn_if_over_limit(const PlanStage& stage, double time_limit_s, std::ostream& err);

// Adds plan.json (with the phases, its own "files and figures" among them),
// the tours, paths and figures.
void add_plan_files(PlanStage& stage, const PlannerArgs& args, OutputFolder& out);

struct DriveStage {
  mission::Drive drive;
  mission::InputLimits limits;
  mission::Metrics metrics;
  mission::Throughput throughput;
};

DriveStage drive_stage(const PlanStage& plan, const DriveArgs& drive, const PlannerArgs& planner, Progress& progress);

void add_drive_files(const PlanStage& plan, const DriveStage& drive, const DriveArgs& args, OutputFolder& out);

std::string summary(const PlanStage& plan, const DriveStage* drive);

// What keeps a run from exit 0, as one line for stderr ("rumex: exit 3:
// 2 of 150 weeds not reached, ..."); empty for a clean run. Clean: every weed
// treated within tolerance but the `never_seen` ones (a field known in
// part), no false weed visited, no limit broken, inside the fence and out
// of the clearances, and, with `must_finish`, done before the time limit.
std::string shortfall(const mission::Metrics& metrics, int never_seen = 0, int false_visited = 0,
                      bool must_finish = false);

// A run's exit code from its shortfall() line: 0 when it is empty, else 3,
// with the line written to `err` (the summary on stdout has the figures;
// this says which of them made the run fail).
int exit_code(const std::string& shortfall, std::ostream& err);

}  // namespace rumex::cli
