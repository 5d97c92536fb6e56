// `rumex run --known-fraction F ...`: the drive through a field the robot
// knows only in part (mission::drive_live), its files and its summary.
#pragma once

#include <string>

#include "arguments.hpp"
#include "output_folder.hpp"
#include "progress.hpp"
#include "rumex/mission/live_drive.hpp"
#include "rumex/mission/metrics.hpp"
#include "rumex/mission/throughput.hpp"
#include "stages.hpp"

namespace rumex::cli {

struct LiveStage {
  mission::LiveDrive live;
  mission::InputLimits limits;
  // Of the true field: weeds reached among all true weeds, solves, limits,
  // the driven path against fence and obstacles.
  mission::Metrics metrics;
  mission::Throughput throughput;  // where the time went (no floor: the segments changed as it drove)
  double offline_plan_m = 0.0;  // the coupled plan of the whole true field (plan.tours[0])
  bool background_search = false;  // --improve-rounds: the summary compares the steps beside it and without
  bool exploration = false;        // --explore: the summary says what it explored, if nothing
};

// `plan` is the true field's (plan_stage): its reference and its coupled
// tour are what the live drive is compared against.
LiveStage live_stage(const PlanStage& plan, const DiscoveryArgs& discovery, const DriveArgs& drive,
                     const PlannerArgs& planner, Progress& progress);

// replan.csv (the re-planning log), metrics.json, log.csv, map.svg.
void add_live_files(const PlanStage& plan, const LiveStage& stage, OutputFolder& out);

std::string live_summary(const PlanStage& plan, const LiveStage& stage);

// Empty for a run that treated every true weed that came into view, stopped
// on no false one, broke no limit, kept inside fence and clearances and
// finished (exit 0); else why it exits 3, one line (shortfall()).
std::string live_shortfall(const LiveStage& stage);

}  // namespace rumex::cli
