// The exploration leg (beyond the paper): once the tour is empty, the robot
// drives to look at the parts of the field its camera never saw, since a
// map from a survey may hide weeds there. A weed found on the way goes to
// the mission, which drives to it and treats it; the exploration goes on
// when the tour is empty again. Greedy: toward the nearest unseen cell the
// robot can stand on, chosen again as soon as that cell has been seen
// (usually from the camera's range, before the robot gets there), until
// no such cell is left or the budget is driven. Driving to see everything is
// costly (RESULTS.md, "Weeds found on the way"): it is asked for, not done
// by default.
//
//   mission::Exploration explore(mission, controller, grid, camera, settings);
//   while (!explore.done()) {
//     for (const Weed& w : camera.new_weeds()) mission.add_weed(w, t);
//     apply(explore.update(state, t, true, 0.0).step.input);  // marks the grid too
//   }
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/mission/coverage.hpp"
#include "rumex/mission/live_mission.hpp"
#include "rumex/nmpc/driver.hpp"
#include "rumex/nmpc/tour_follower.hpp"

namespace rumex::mission {

struct ExplorationSettings {
  // Of the coverage grid drive_live builds (larger on a field of more than
  // a million such cells); an Exploration uses the grid it is given.
  double cell_m = 0.5;
  double budget_m = INFINITY;  // at most this much driven on exploration legs
  // The follower's for the legs (their ends are passed, not stopped on);
  // its turning_radius_m is the legs' radius.
  nmpc::FollowerSettings follower;
  // Set: a cell is driven to only where the robot has room to turn round
  // (two turning radii inside the fence and off the obstacles' clearances;
  // the cells nearer are seen from there), and the legs go round what
  // blocks them. Null: anywhere.
  std::shared_ptr<const dtsp::FreeSpaceLengths> free_space;
  // The exploration ends after this many legs in a row that ended without
  // their cell in view (a cell the robot could not get to see).
  int max_failed_legs = 10;
};

class Exploration : public nmpc::Driver {
 public:
  // Drives `mission` (the caller's, kept alive for the whole drive) and,
  // when its tour is empty, the exploration legs, on the mission's
  // controller. Throws std::invalid_argument for a negative or NaN budget,
  // or max_failed_legs below 1.
  Exploration(LiveMission& mission, nmpc::NmpcController& controller, CoverageGrid grid, Camera camera,
              ExplorationSettings settings);

  // One sample: marks what the camera sees from `state`, then the mission's
  // input while it has weeds to drive to, else the exploration leg's.
  nmpc::DriverOutput update(std::span<const double> state, double t_s, bool trusted = true,
                            double position_std_m = 0.0) override;
  // The mission's tour empty and nothing left to look at (or the budget spent).
  bool done() const override { return mission_.done() && exhausted_; }
  const std::vector<nmpc::WeedVisit>& visits() const override { return mission_.visits(); }
  dubins::Pose visited_weed(std::size_t visit) const override { return mission_.visited_weed(visit); }
  int detours_found() const override { return mission_.detours_found() + past_detours_ + (leg_ ? leg_->detours_found() : 0); }

  const CoverageGrid& coverage() const { return grid_; }
  double explored_m() const { return explored_m_; }  // driven on exploration legs
  int legs() const { return legs_; }                 // targets driven toward

 private:
  // A leg from `robot` toward the nearest unseen cell, or none (exhausted);
  // a cell with no way there through free space counts as a failed leg.
  void next_leg(const dubins::Pose& robot);
  // The leg toward the nearest unseen cell not given up (none left:
  // exhausted); false, with target_ set, if there is no way there.
  bool start_leg(const dubins::Pose& robot);
  // Ends the leg being driven, keeping the count of its detours.
  void drop_leg();

  LiveMission& mission_;
  nmpc::NmpcController& controller_;
  CoverageGrid grid_;
  Camera camera_;
  ExplorationSettings settings_;
  std::unique_ptr<nmpc::TourFollower> leg_;
  Point target_;
  std::vector<Point> given_up_;  // targets a finished leg did not see: not chosen again
  int failed_in_a_row_ = 0;
  std::optional<Point> last_position_;  // while exploring, for explored_m
  double explored_m_ = 0.0;
  int legs_ = 0;
  int past_detours_ = 0;
  bool exhausted_ = false;
};

}  // namespace rumex::mission
