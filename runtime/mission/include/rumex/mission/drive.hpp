// The local layer for a planned tour: the closed-loop NMPC run from the
// robot's start pose over the tour's segments, with the field's obstacles.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "rumex/mission/field.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "rumex/sim/closed_loop.hpp"

namespace rumex::mission {

struct DriveProgress {
  int weeds_treated = 0;
  int weeds_total = 0;
  double sim_time_s = 0.0;
  double mean_solve_ms = 0.0;
};

struct DriveSettings {
  // Where the robot stands at t = 0; default: on the tour's first stop. With
  // a start pose, a closed tour is entered at the stop nearest to it (by
  // Dubins length) through a lead-in segment. An open path's own start wins.
  std::optional<dubins::Pose> start;
  // Also drive the closing segment back to the first weed (the paper's closed
  // tour); by default the run ends on the last weed.
  bool closed = false;
  double turning_radius_m = 0.55;  // of the lead-in segment: the plan's radius
  nmpc::NmpcSettings nmpc;
  nmpc::Tuning tuning;
  sim::SimulationSettings simulation;  // max_time_s <= 0: enough for the tour
  std::function<void(const DriveProgress&)> progress;  // after every sample
};

struct Drive {
  std::vector<dubins::Path> segments;  // as driven: lead-in first, each detour as its chain of pieces
  std::vector<int> weed_of_segment;    // field index of the weed each segment ends on; -1: a via point
  sim::SimulationResult result;
};

// Throws std::invalid_argument if the start pose lies inside an obstacle's
// clearance (robot radius), or for a module that is not an OCP of models/ocp.
Drive drive_tour(const rumex_nlp& model, const Field& field, const Tour& tour, const DriveSettings& settings);

}  // namespace rumex::mission
