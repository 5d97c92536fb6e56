// Drives a tour segment by segment (Ghorab & Lorenzen, step 5 of the NMPC
// algorithm): the controller works on one Dubins segment until the robot is
// on its end within a tolerance with s near 1, then stops there for a dwell
// time (the weed is removed) and moves on to the next segment.
//
// Beyond the paper, for a robot that slips and is localised with noise:
// "stopped" is judged from the commanded motion (the model's speed under the
// applied input), never from two noisy positions; near the weed the robot
// comes in no faster than stops it a few of the estimate's standard
// deviations short, and creeps from there; under slip an approach may end
// on a straight line instead of the plan's last turn
// (straight_finish_slack_m); the prediction is replayed while stopping only
// as long as the robot stays on it, else it brakes; a dwelling robot stands;
// an approach that misses (the weed passed, or the robot at rest beside it)
// is retried along the Dubins path from where the robot is to the weed that,
// with the leg on from there, is shortest, at any heading from which it can
// drive on (a short arc, or the loop a forward-only robot needs; near the
// fence or an obstacle, the plan's), or round what blocks that path (a
// detour chain, its joints passed in motion); near the fence and obstacles
// under slip it drives at most near_obstacle_speed_mps; and every weed has a
// bounded number of tries and of time, after which it is reported missed
// and the robot goes on. Nothing waits for ever.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/nmpc/driver.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"

namespace rumex::nmpc {

struct FollowerSettings {
  double position_tolerance_m = 0.05;  // the paper's figure
  // A stop that leaves its prediction (slip, or an estimate that moved)
  // brakes once this close to the weed, and solves on toward it farther out:
  // half the tolerance, a margin for the slip while braking and for the
  // estimate's own error.
  double aim_tolerance_m = 0.025;
  double s_epsilon = 1e-3;             // reached needs s >= 1 - s_epsilon
  double stop_speed_mps = 0.01;        // "stopped" below this commanded speed
  double dwell_s = 1.0;                // time standing on each weed
  // A robot whose estimate is within the tolerance but not yet sure enough
  // of it at the end of the dwell (see update's position_std_m) stands up to
  // this much longer before the weed is retried.
  // (6 s: at 2 cm fixes an estimate 4 cm off needs some 40 fixes to be sure,
  // and a retry's loop costs 10 s.)
  double confirm_dwell_s = 6.0;
  // The wait ends sooner, in a retry, once being sure by its end would take
  // the estimate moving toward the weed by more than this many of the
  // deviations the fixes still to come can move it (a standing robot's
  // estimate narrows at the rate it did since the dwell began; one that
  // does not narrow is retried at once), and an estimate just outside the
  // tolerance waits too where it may yet be sure. Infinity: wait the whole
  // time. (2: a wait given up had less than a 2.3 % chance; on the meadow
  // at slip 0.01 / 2 cm fixes 1 gave up waits that would have ended sure,
  // and more retries: 9 seeds 1.27 -> 1.28 x the noise-free time, 2 and 3
  // 1.26 x; benchmarks/RESULTS.md.)
  double confirm_hope_sigmas = 2.0;
  // How sure "treated" must be: the estimate's distance to the weed plus
  // this many of its standard deviations (its widest direction) within the
  // tolerance. What decides is the estimate's error along the line to the
  // weed, one-sided: 2 sigmas let 2.3 % of the weeds judged at the margin
  // through beyond it (measured: 1 weed a run at 5.1-5.3 cm on the meadow
  // at 2 cm fixes), 3 let 0.13 %.
  double treated_confidence_sigmas = 3.0;
  // A via point (a segment that ends on no weed, e.g. a detour around an
  // obstacle) is passed, not stopped on: the next segment starts once the
  // robot is this close to it with s >= 1 - via_s_epsilon.
  double via_tolerance_m = 0.3;
  double via_s_epsilon = 0.05;

  // Radius of the paths the follower plans itself (retries, rejoining after
  // a push): the plan's radius, above the controller's r_min.
  double turning_radius_m = 0.55;
  // The approach's speed: at most what stops the robot, braking as hard as
  // the model allows, this many of the estimate's standard deviations before
  // the weed (update's position_std_m), and the creep speed from there; 0:
  // no limit. A robot that brakes at its limit onto an estimate that then
  // moves a centimetre or two toward the weed overshoots it and drives a
  // loop to retry. Without noise the margin is nil and the limit is the
  // braking the solver plans anyway.
  double approach_margin_sigmas = 5.0;
  double approach_creep_mps = 0.05;
  // Within keep_within's margin of the fence or an obstacle, the robot
  // drives no faster than this, m/s (braking to it within the rate limits;
  // infinity: as fast as the model allows). Under slip the controller cuts
  // past a tree at its constraint, and at full speed a few samples' slip
  // toward the tree left the solver infeasible and the robot's disc in the
  // tree; slower, every metre has more samples to correct it in.
  double near_obstacle_speed_mps = INFINITY;
  // An approach along the plan often ends on a turn of the plan's radius,
  // where the controller has only the curvature between that and its r_min
  // to take out what slip puts on the outside of the turn (measured on the
  // meadow under slip: those approaches missed twice as often as ones that
  // end on a straight line). Where a turn and a straight line reach the weed
  // (at another heading) and this approach plus the leg after it are no more
  // than this much longer than along the plan, the follower drives that
  // instead, if both keep within keep_within. Near the fence or an obstacle
  // (two turning radii), and before a detour, the plan's heading is kept:
  // it is also the way out; on the last segment too where the tour may go
  // on (tour_may_go_on). 0: the plan as it is.
  double straight_finish_slack_m = 0.0;
  // Whether more segments may follow the tour's last (replace_after; a
  // live mission hands its follower a leg at a time): then the last weed is
  // reached at the plan's heading, by straight finishes and retries alike,
  // since a heading the plan did not choose can cost the leg to come a loop
  // (meadow, weeds found on the way, slip 0.005 / 1 cm fixes: 437 m driven
  // when straight finishes weighed no leg on, 373 m at the plan's headings).
  bool tour_may_go_on = false;
  // Approaches per weed, the first included; then the weed is missed.
  int max_tries = 3;
  // Paths re-planned from the robot's pose per weed after it was pushed off
  // its prediction (or the solver gave up on it); then the weed is missed.
  int max_rejoins = 5;
  // Pushed off: the robot is this far from where the last prediction put it,
  // or the solver failed this many samples in a row (solves cut by their
  // deadline not counted: the next one resumes where they stopped).
  double rejoin_distance_m = 0.25;
  int rejoin_after_failures = 10;
  // Stopping replays the last prediction while the robot stays this close to
  // it; farther off, see aim_tolerance_m.
  double replay_deviation_m = 0.01;
  // Time allowed for one approach: its path at this crawl, plus the slack.
  double crawl_speed_mps = 0.1;
  double approach_slack_s = 10.0;
  // A stop that has not come to rest on the weed after this long is retried.
  double stopping_timeout_s = 5.0;
  // Where the follower's own paths (retries, rejoins, restarts from the
  // robot's pose) may go: the field's fence and obstacles for a robot disc
  // somewhat larger than the controller's, checked exactly. A path through
  // an obstacle or across the fence would drive the robot onto the
  // controller's constraints, where a robot that only drives forward can be
  // trapped facing into them. Null: anywhere.
  std::shared_ptr<const freespace::FreeSpace> keep_within;
  // Where no single Dubins path from the robot keeps within (a robot held
  // at an obstacle's constraint stands inside keep_within's margin), the
  // follower searches a detour (rumex::detour, at most detour_expansions
  // poses: milliseconds, on the rare sample that needs it) for a disc that
  // just fits where the robot stands, but not below this radius (the
  // controller's clearance, on which the robot would be held again); where
  // none is found, the paths and then a detour for a disc of this radius.
  double detour_min_radius_m = 0.0;
  std::size_t detour_expansions = 20000;
};

class TourFollower : public Driver {
 public:
  // `tour[i]` ends on weed i, unless ends_on_weed[i] is false (a via point;
  // empty: every segment ends on a weed). Throws std::invalid_argument for an
  // empty tour, a mask of the wrong size, or settings out of range.
  TourFollower(NmpcController& controller, std::vector<dubins::Path> tour, const FollowerSettings& settings = {},
               std::vector<bool> ends_on_weed = {});

  using Output = DriverOutput;

  // One sample at time t_s with the robot's state as best known (a filtered
  // estimate, or the measurement); returns the input to apply. `trusted`
  // false (e.g. no localisation for too long): brake, and decide nothing.
  // `position_std_m`, the estimate's uncertainty: a weed counts as treated
  // only if the estimate is within the tolerance less
  // treated_confidence_sigmas of that, so that the truth is too.
  Output update(std::span<const double> state, double t_s, bool trusted = true,
               double position_std_m = 0.0) override;

  bool done() const override { return phase_ == Phase::kDone; }

  // For a tour that changes while it is driven (mission::LiveMission).
  // Replaces the segments after `segment` (the current one or later) by
  // these, each ending on a weed or not; the segment being driven stays.
  // On a follower that is done, new segments start it again at the next
  // update, from where the robot stands. Throws std::invalid_argument for a
  // segment before the current one or masks of the wrong size.
  void replace_after(int segment, std::vector<dubins::Path> segments, std::vector<bool> ends_on_weed);
  // At the next update the current segment ends with no visit (its weed was
  // not there) and the follower goes on with `segment`, from where the
  // robot is (a path from its pose, as after a missed weed). Throws
  // std::invalid_argument unless the current segment < segment < segments().
  void skip_to(int segment);
  int segments() const { return static_cast<int>(tour_.size()); }
  // One entry per weed segment finished so far, treated or missed.
  const std::vector<WeedVisit>& visits() const override { return visits_; }
  dubins::Pose visited_weed(std::size_t visit) const override { return tour_[visits_[visit].segment].end(); }
  int segment() const { return segment_; }
  // The path being driven now: the planned segment, or the follower's own
  // retry or rejoin path to the same end (or a piece of its detour).
  const dubins::Path& current_path() const { return path_; }
  // Detours the follower searched for its own paths, and of those found.
  int detours_searched() const { return detours_searched_; }
  int detours_found() const override { return detours_found_; }

 private:
  // Drives `chain` (one path, or a detour's pieces joined at via points)
  // toward the current segment's end.
  void start_chain(std::vector<dubins::Path> chain, double t_s, double heading_rad);
  void start_path(const dubins::Path& path, double t_s, double heading_rad) { start_chain({path}, t_s, heading_rad); }
  // The first approach of the current segment's weed along `path`, or along
  // one that ends straight (FollowerSettings::straight_finish_slack_m).
  void start_approach(const dubins::Path& path, double t_s, double heading_rad);
  // The path that ends straight instead of `path`, or nothing.
  std::optional<dubins::Path> straight_finish(const dubins::Path& path) const;
  // Whether the current segment's weed may be reached at another heading
  // than the plan's: not near the fence or an obstacle, where the plan's
  // heading is also the way out, nor before a detour, which leaves at it,
  // nor on the last segment of a tour that may go on.
  bool heading_at_weed_is_free() const;
  // The length of the leg on from `at` (the current weed at some heading)
  // to the next segment's end, if that leg is free in `within` (null: any;
  // 0 after the last weed); nothing where it is not.
  std::optional<double> way_on_m(const dubins::Pose& at, const freespace::FreeSpace* within) const;
  // Toward the same end from the robot's pose, as a retry (counts a try) or
  // a rejoin; past the bounds, the weed is missed and the robot goes on.
  Event replan(std::span<const double> state, double t_s, bool as_retry);
  // Finishes the current segment (treated or missed; with record false,
  // dropped: no visit, and the next starts from the robot) and starts the next.
  void next_segment(std::span<const double> state, double t_s, bool record = true);
  // The path from the robot to the current segment's end that stays within
  // keep_within and, with the leg on from there, is shortest: at the
  // planned heading if it can, or at any heading (any_heading: a retry,
  // where only the position matters, if heading_at_weed_is_free) from which
  // the leg on keeps within too; where none does, a detour's chain, then the
  // same with the least margin; where none is found, the path at the plan's
  // heading (the controller's constraints still keep the robot clear).
  std::vector<dubins::Path> path_from_robot(std::span<const double> state, bool any_heading);
  // Whether the path being driven ends on the weed (not on a via point,
  // nor on a joint of the follower's own detour).
  bool ends_on_weed_now() const { return pending_.empty() && ends_on_weed_[segment_]; }
  // A free chain from the robot to `end` round what blocks the direct
  // paths, or nothing (see FollowerSettings::detour_min_radius_m).
  std::vector<dubins::Path> detour_from(const dubins::Pose& robot, const dubins::Pose& end);
  bool approach_failed(std::span<const double> state, double s) const;
  double distance_to_end(std::span<const double> state) const;
  // What the last sample left: stopped, treated, missed, pushed off; may
  // move on to another path or segment. Returns the event, if any.
  Event decide(std::span<const double> state, double t_s, double position_std_m);
  // The input for this sample on the (possibly new) path, and whether the
  // weed or via point was reached by it.
  void control(std::span<const double> state, double t_s, Output& out);
  double allowance_s() const;
  // Dwelling past dwell_s, not yet sure of the weed: whether the fixes of
  // the rest of confirm_dwell_s may still make it sure
  // (FollowerSettings::confirm_hope_sigmas).
  bool may_yet_be_sure(double error_m, double position_std_m, double t_s) const;
  // The longest a robot stands on a weed before it is judged or retried:
  // the dwell and the wait for a sure estimate.
  double longest_dwell_s() const { return settings_.dwell_s + settings_.confirm_dwell_s; }
  // Before a solve: the speed limit near the fence or an obstacle
  // (FollowerSettings::near_obstacle_speed_mps) and on the approach
  // (approach_margin_sigmas), from the robot's pose, its distance to the
  // path's end and its ground speed now.
  void limit_speed(std::span<const double> state, double distance_m, double speed_mps);
  // Whether the robot at `state` stands under zero input (the unicycle does;
  // a model with a speed state keeps its speed).
  bool zero_input_stops(std::span<const double> state) const;

  NmpcController& controller_;
  std::vector<dubins::Path> tour_;
  FollowerSettings settings_;
  std::vector<bool> ends_on_weed_;
  int segment_ = 0;
  int skip_to_ = -1;  // skip_to's segment, taken at the next update; -1: none
  dubins::Path path_;
  std::vector<dubins::Path> pending_;  // the rest of the follower's own detour after path_
  Phase phase_ = Phase::kDriving;
  bool started_ = false;
  double path_start_s_ = 0.0;
  double position_std_m_ = 0.0;  // the last update's
  double phase_start_s_ = 0.0;
  double dwell_start_std_m_ = 0.0;  // position_std_m when the dwell began
  int tries_ = 1;
  int rejoins_ = 0;
  int resting_samples_ = 0;  // in a row, driving, at the end of s, off the weed
  double last_s_ = 0.0;      // s of the last step's prediction
  int failures_in_a_row_ = 0;  // failed solves on the current path
  bool braking_ = false;       // this stop brakes instead of replaying
  WeedVisit current_;
  std::vector<WeedVisit> visits_;
  // keep_within's shapes for a disc of detour_min_radius_m: where nothing
  // keeps keep_within's margin, the paths that keep this one (null: none).
  std::shared_ptr<const freespace::FreeSpace> least_margin_;
  std::vector<double> zero_input_;  // [nu] zeros, for zero_input_stops
  int detours_searched_ = 0;
  int detours_found_ = 0;
};

}  // namespace rumex::nmpc
