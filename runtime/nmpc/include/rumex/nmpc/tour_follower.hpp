// Drives a tour segment by segment (Ghorab & Lorenzen, step 5 of the NMPC
// algorithm): the controller works on one Dubins segment until the robot is
// on its end within a tolerance with s near 1, then stops there for a dwell
// time (the weed is removed) and moves on to the next segment.
#pragma once

#include <span>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"

namespace rumex::nmpc {

struct FollowerSettings {
  double position_tolerance_m = 0.05;  // the paper's figure
  double s_epsilon = 1e-3;             // reached needs s >= 1 - s_epsilon
  double stop_speed_mps = 0.01;        // "stopped" below this speed
  double dwell_s = 1.0;                // time standing on each weed
  // A via point (a segment that ends on no weed, e.g. a detour around an
  // obstacle) is passed, not stopped on: the next segment starts once the
  // robot is this close to it with s >= 1 - via_s_epsilon.
  double via_tolerance_m = 0.3;
  double via_s_epsilon = 0.05;
};

enum class Phase { kDriving, kStopping, kDwelling, kDone };

struct WeedVisit {
  int segment = 0;              // the weed ends this segment
  double reached_at_s = 0.0;    // first within tolerance
  double treated_at_s = 0.0;    // end of the dwell
  double final_error_m = 0.0;   // distance to the weed at the end of the dwell
};

class TourFollower {
 public:
  // `tour[i]` ends on weed i, unless ends_on_weed[i] is false (a via point;
  // empty: every segment ends on a weed). Throws std::invalid_argument for an
  // empty tour or a mask of the wrong size.
  TourFollower(NmpcController& controller, std::vector<dubins::Path> tour, const FollowerSettings& settings = {},
               std::vector<bool> ends_on_weed = {});

  struct Output {
    StepResult step;
    int segment = 0;
    Phase phase = Phase::kDriving;
  };

  // One sample at time t_s with the measured state; returns the input to apply.
  Output update(std::span<const double> state, double t_s);

  bool done() const { return phase_ == Phase::kDone; }
  const std::vector<WeedVisit>& visits() const { return visits_; }
  int segment() const { return segment_; }

 private:
  NmpcController& controller_;
  std::vector<dubins::Path> tour_;
  FollowerSettings settings_;
  std::vector<bool> ends_on_weed_;
  int segment_ = 0;
  Phase phase_ = Phase::kDriving;
  bool started_ = false;
  double dwell_start_s_ = 0.0;
  std::vector<double> last_state_;
  double last_t_s_ = 0.0;
  std::vector<WeedVisit> visits_;
};

}  // namespace rumex::nmpc
