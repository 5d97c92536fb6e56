// What a closed loop asks of whatever drives the robot sample by sample:
// the tour follower (a tour fixed before the drive), or
// mission::LiveMission (a tour that changes on the way). sim::simulate runs
// either.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"

namespace rumex::nmpc {

enum class Phase { kDriving, kStopping, kDwelling, kDone };

// What the follower decided at a sample, beside the input (for logs and counts).
enum class Event {
  kNone,
  kRetry,      // the approach missed: a new path to the same weed
  kRejoin,     // pushed off the prediction: the path re-planned from the robot
  kMissed,     // out of tries or time: the weed is given up, on to the next
  kSafeStop,   // no trusted state (localisation lost): braking, no solve
};
const char* to_string(Event event);

struct WeedVisit {
  int segment = 0;              // the weed ends this segment
  double reached_at_s = 0.0;    // first within tolerance (of the try that succeeded)
  double treated_at_s = 0.0;    // end of the dwell; for a missed weed, when it was given up
  double final_error_m = 0.0;   // distance to the weed at the end of the dwell (as the follower saw it)
  int tries = 1;                // approaches it took
  bool missed = false;          // given up: never treated
};

struct DriverOutput {
  StepResult step;
  int segment = 0;
  Phase phase = Phase::kDriving;
  Event event = Event::kNone;
};

class Driver {
 public:
  virtual ~Driver() = default;
  // One sample: the robot's state as best known in, the input to apply out
  // (TourFollower::update says what `trusted` and `position_std_m` mean).
  virtual DriverOutput update(std::span<const double> state, double t_s, bool trusted, double position_std_m) = 0;
  virtual bool done() const = 0;
  // One entry per weed finished so far, treated or missed.
  virtual const std::vector<WeedVisit>& visits() const = 0;
  // Where the weed of visits()[visit] stands.
  virtual dubins::Pose visited_weed(std::size_t visit) const = 0;
  // Detours the driver's own paths (retries, rejoins) went round.
  virtual int detours_found() const = 0;
};

}  // namespace rumex::nmpc
