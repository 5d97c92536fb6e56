// Faults the simulated robot can be put through, each over a window of time:
// what a field robot meets (an RTK dropout under a tree, a garbage fix, a
// slide on wet grass, a solver that fails or overruns its deadline).
#pragma once

#include <numbers>
#include <vector>

namespace rumex::sim {

enum class FaultKind {
  kDropout,           // no measurement at all
  kNonFinite,         // measurements arrive as NaN
  kMeasurementJump,   // measured position offset by jump_m (the robot has not moved)
  kPoseJump,          // at from_s the robot itself is displaced by jump_m (duration unused)
  kSolverFailure,     // every solve fails (Ipopt's iteration limit set to 0)
  kSolverOverrun,     // every solve is cut by its deadline before its first iteration
  kSlowSolver,        // every solve is cut after `iterations` iterations, as on a
                      // computer too slow for its deadline (the cut resumed next sample)
};
const char* to_string(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kDropout;
  double from_s = 0.0;
  double duration_s = 1.0;
  double jump_m = 0.5;                                 // jumps only
  double jump_direction_rad = std::numbers::pi / 2;  // in the field frame
  int iterations = 4;                                  // kSlowSolver only
  bool active_at(double t_s) const { return t_s >= from_s && t_s < from_s + duration_s; }
};

}  // namespace rumex::sim
