// The local layer for a planned tour: the closed-loop NMPC run from the
// robot's start pose over the tour's segments, with the field's obstacles.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "rumex/mission/field.hpp"
#include "rumex/mission/half_planes.hpp"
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

// Gives the controller, before each sample, the field's obstacles and fence
// nearest to the robot: its slots hold only so many, and those within its
// horizon are the ones that bind. Keeps references to both.
class NearestConstraints {
 public:
  NearestConstraints(const Field& field, nmpc::NmpcController& controller, double robot_radius_m);
  bool needed() const;  // false: an open field, nothing to give
  void operator()(std::span<const double> state) const;

 private:
  const Field& field_;
  nmpc::NmpcController& controller_;
  HalfPlaneSource fence_and_polygons_;
  std::size_t slots_, plane_slots_;
  double reach_m_;
  bool planes_wanted_;
  mutable std::vector<nmpc::Circle> circles_;  // scratch, reused every sample
  mutable std::vector<nmpc::HalfPlane> planes_;
};

// settings.simulation with what the field adds: the follower's own paths
// kept clear of the fence and obstacles.
sim::SimulationSettings loop_settings(const Field& field, const DriveSettings& settings);

// Throws std::invalid_argument if the start pose lies inside an obstacle's
// clearance (robot radius), or for a module that is not an OCP of models/ocp.
Drive drive_tour(const rumex_nlp& model, const Field& field, const Tour& tour, const DriveSettings& settings);

}  // namespace rumex::mission
