// The options `plan`, `simulate` and `run` share, registered on a subcommand
// with their units and defaults (the values land in arguments.hpp's structs).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "arguments.hpp"

namespace rumex::cli {

// The range of each numeric option, checked on its text (finite, within
// bounds, the option named in the message) and shown in --help.
extern const CLI::Validator kRadius, kHeadings, kRounds, kRemovalRounds, kTimeLimit, kRefine, kStartPosition,
    kHeading, kWeight, kOffsetWeight, kInputChange, kTerminalTolerance, kRobotRadius, kDwell, kReachTolerance, kNoise,
    kMaxTime, kTimeBudget, kTries, kSeed;

void add_planner_options(CLI::App& command, PlannerArgs& args);
// with_start: also register --start (simulate; plan and run have the planner's).
void add_drive_options(CLI::App& command, DriveArgs& args, bool with_start);
void add_start_option(CLI::App& command, std::vector<double>& start);
// --skip-unreachable, for the commands that plan (plan and run).
void add_skip_option(CLI::App& command, PlannerArgs& args);
void add_common_options(CLI::App& command, CommonArgs& args);
// --known-fraction, --sensor-range, --field-of-view, --false-detections,
// --discovery-seed (run only).
void add_discovery_options(CLI::App& command, DiscoveryArgs& args);

}  // namespace rumex::cli
