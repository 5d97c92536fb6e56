// The steps the subcommands share: plan a field, drive a tour, and the files
// and the summary each step produces.
#pragma once

#include <optional>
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
};

// Refuses the weeds the robot cannot visit (reachable_field), or with
// args.skip_unreachable plans the rest.
PlanStage plan_stage(const std::string& field_path, const PlannerArgs& args, double robot_radius_m,
                     Progress& progress);

// A stage for a tour read from tour.csv (for `simulate`).
PlanStage read_tour_stage(const std::string& tour_path, const std::string& field_path, const PlannerArgs& args,
                          double robot_radius_m);

void add_plan_files(const PlanStage& stage, const PlannerArgs& args, OutputFolder& out);

struct DriveStage {
  mission::Drive drive;
  mission::InputLimits limits;
  mission::Metrics metrics;
  mission::Throughput throughput;
};

DriveStage drive_stage(const PlanStage& plan, const DriveArgs& drive, const PlannerArgs& planner, Progress& progress);

void add_drive_files(const PlanStage& plan, const DriveStage& drive, const DriveArgs& args, OutputFolder& out);

std::string summary(const PlanStage& plan, const DriveStage* drive);

// 0 for a run that treated every weed within tolerance, broke no limit and
// stayed inside the fence and out of the obstacles; 3 otherwise.
int exit_code(const mission::Metrics& metrics);

}  // namespace rumex::cli
