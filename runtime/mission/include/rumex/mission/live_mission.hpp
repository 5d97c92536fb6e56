// The robot's loop with a tour that changes on the way (beyond the paper):
// the mission owns the weeds still to visit (dtsp::LiveTour) and the tour
// follower that drives them, and keeps the two in step. The follower only
// ever holds the segment it drives and the one after; a weed the camera
// finds, or one found absent, changes what comes after at once, and the
// segment under the controller stays as it is (only a drop of the weed
// being driven to ends it, and the robot goes on from where it stands).
//
//   mission::LiveMission mission(controller, weeds, plan, robot_pose, settings);
//   while (!mission.done()) {
//     for (const Weed& w : camera.new_weeds()) mission.add_weed(w, t);
//     for (int id : camera.absent_weeds()) mission.remove_weed(id, t);
//     apply(mission.update(localisation.state(), t, true, 0.0).step.input);
//   }
//
// A LiveMission is an nmpc::Driver, so sim::simulate drives it as it drives
// a fixed tour (mission::drive_live does, with a simulated camera).
#pragma once

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rumex/dtsp/live_tour.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/driver.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "rumex/nmpc/tour_follower.hpp"

namespace rumex::mission {

struct LiveMissionSettings {
  // The tour's: radius, candidate headings, insertion places, and the free
  // space, which also gives the segments their detours.
  dtsp::LiveTourOptions tour;
  // The follower's, as for a fixed tour; its turning_radius_m is set to the
  // tour's.
  nmpc::FollowerSettings follower;
  // Set: improvement in the background. Each time the robot arrives on a
  // weed, the coupled search starts on a thread of its own (one core:
  // threads is set to 1) on the rest of the tour after the next stop, an
  // open path from that stop, and the next arrival takes its plan if it is
  // shorter, with the weeds found since put in and those found absent left
  // out (dtsp::LiveTour::adopt_rebased); the leg being driven is never
  // touched. Its turning radius, headings and free space are the tour's;
  // its progress callback is not called. A mission destroyed while a
  // search runs waits for it to end.
  std::optional<dtsp::PlanOptions> improve;
  // With improve: the search starts from the tour's own order (its
  // PlanOptions::start_order), and its plan's headings are re-chosen from
  // this many per weed (dtsp::refine_headings, within the search's
  // time_limit_s, on its thread, pausing as the search does) as the first
  // plan's were; 0: the search's K. Without both, a plan can
  // seldom beat a tour whose headings were refined.
  int improve_fine_headings = 0;
  // With improve: wait at the arrival for the search started at the one
  // before, so that a run depends on its seeds and the discovery sequence
  // only (simulation). False: take it only if done by then (a robot's
  // real-time loop, where a search that takes longer than a leg waits for
  // the next arrival).
  bool wait_for_improvement = false;
  // With improve: a search starts at every improve_every-th arrival only
  // (1: at each). Fewer searches leave the other core idle for longer (a
  // robot that saves power, or shares the core); and legs that alternate
  // with and without a search show, in one run, what it costs the solves.
  int improve_every = 1;
  // With improve: the search stands still while update() solves (its
  // PlanOptions::pause_point waits on a flag update() raises around the
  // follower's step), so it does not compute beside a solve. In a 10 Hz
  // loop that solves for 2 ms the search still has 98 % of its core. Its
  // set-up's Dubins costs and its heading refinement pause too, between
  // weeds. Measured in runs whose legs alternate with and without a search
  // (improve_every 2; benchmarks/RESULTS.md, "Weeds found on the way"):
  // with the pause the control steps beside the search are as fast as those
  // without it, median and p99; without it, slower. Off, the search keeps
  // improve->pause_point, the caller's own.
  bool pause_improvement_while_solving = true;
};

// What the robot drives from one pose to the next: the detour chain round
// what blocks the Dubins path through `free_space`, or (free, no detour
// found, or no free space) the plain path, the controller's constraints
// keeping the robot clear.
std::vector<dubins::Path> drivable_leg(const dtsp::FreeSpaceLengths* free_space, const dubins::Pose& from,
                                       const dubins::Pose& to, double turning_radius_m);

enum class LiveEventKind {
  kAdded,    // a weed found on the way, inserted
  kDropped,  // a weed of the map found not there, taken out
  kTreated,  // stood on within the tolerance for the dwell
  kMissed,   // given up by the follower after its tries
  kImproved, // the background search's plan of the rest, shorter, taken in
};
const char* to_string(LiveEventKind kind);

// A line of the re-planning log.
struct LiveEvent {
  double t_s = 0.0;
  LiveEventKind kind = LiveEventKind::kAdded;
  int weed_id = 0;
  // Wall time of the change as the robot's loop pays it: the tour's and the
  // follower's next leg (added, dropped; improved: the search, on its own
  // thread); 0 for the others.
  double latency_ms = 0.0;
  // The rest of the tour, from the stop driven to, before and after (each
  // an O(n) sum of Dubins lengths, outside latency_ms).
  double length_before_m = 0.0;
  double length_after_m = 0.0;
};

class LiveMission : public nmpc::Driver {
 public:
  // The robot stands at `robot` and drives the plan's weeds in its order
  // (weeds[i] has id i) from there. The controller is the caller's, set up
  // (tuning, obstacles) and kept for the whole mission. Throws
  // std::invalid_argument for a plan that is not a tour of the weeds, or
  // settings out of range.
  LiveMission(nmpc::NmpcController& controller, const std::vector<dtsp::Weed>& weeds, const dtsp::Plan& plan,
              const dubins::Pose& robot, LiveMissionSettings settings);

  // A weed found on the way: inserted into the tour after the stop driven
  // to (dtsp::LiveTour::add_weed, whose errors it throws). Returns its id.
  int add_weed(const dtsp::Weed& weed, double t_s);
  // A weed of the tour that is not there: taken out; if it is the one
  // driven to, the next update leaves that leg for one from the robot's
  // pose to the next stop. Throws std::invalid_argument for an id not in
  // the tour.
  void remove_weed(int id, double t_s);

  // One sample (nmpc::Driver): the follower's input for the segment driven.
  nmpc::DriverOutput update(std::span<const double> state, double t_s, bool trusted = true,
                            double position_std_m = 0.0) override;
  // Every weed of the tour treated or missed.
  bool done() const override;
  // One per weed finished, treated or missed, in the order driven;
  // visit_ids()[k] is the id of visits()[k]'s weed.
  const std::vector<nmpc::WeedVisit>& visits() const override { return visits_; }
  const std::vector<int>& visit_ids() const { return visit_ids_; }
  dubins::Pose visited_weed(std::size_t visit) const override { return visit_poses_[visit]; }
  int detours_found() const override;

  const dtsp::LiveTour& tour() const { return tour_; }
  const std::vector<LiveEvent>& log() const { return log_; }
  // A background search is under way (started at an arrival, its plan not
  // yet done): what a loop reads to tell the solves that ran beside the
  // search from those that had the machine to themselves.
  bool search_under_way() const;
  // Background searches started so far (at most one an arrival).
  int searches_started() const { return searches_started_; }

 private:
  // What the robot drives from one pose to the next: the Dubins path, or
  // the detour chain round what blocks it.
  std::vector<dubins::Path> leg(const dubins::Pose& from, const dubins::Pose& to) const;
  // Gives the follower, after the segment that ends on the stop driven to,
  // the leg to the stop after it, if that changed.
  void refresh_upcoming();
  // Puts `next` (a leg ending on weed_id; empty: nothing) after the segment
  // that ends on the stop driven to, in place of what came after it.
  void replace_upcoming(std::vector<dubins::Path> next, int weed_id);
  // Books the visits the follower finished and follows it onto the next leg.
  void follow_up();
  // A follower that starts from the robot's pose to the tour's first stop.
  void restart(const dubins::Pose& robot);
  // On a weed (the follower dwelling at the end of the leg to the stop
  // driven to): take the background search's plan, start the next one.
  void on_arrival(double t_s);

  struct Improvement {
    std::vector<dtsp::LiveStop> stops;  // the anchor (the stop it is for) first
    double seconds = 0.0;
  };

  nmpc::NmpcController& controller_;
  LiveMissionSettings settings_;
  dtsp::LiveTour tour_;
  std::unique_ptr<nmpc::TourFollower> follower_;
  std::vector<int> weed_of_segment_;  // per follower segment: the weed id it ends on, -1 a via point or the end
  int target_last_ = 0;               // the follower segment that ends on the stop driven to
  int upcoming_id_ = -2;              // the weed whose leg follows it (-2: none)
  double upcoming_heading_ = 0.0;
  std::size_t visits_booked_ = 0;     // of the current follower's
  bool front_dropped_ = false;        // the stop driven to was removed: the next update leaves its leg
  bool idle_ = false;                 // nothing left to drive; a weed added starts a new follower
  int past_detours_ = 0;              // of followers replaced
  std::vector<nmpc::WeedVisit> visits_;
  std::vector<int> visit_ids_;
  std::vector<dubins::Pose> visit_poses_;
  std::vector<LiveEvent> log_;
  int arrived_on_ = -1;         // the follower segment whose arrival was handled
  long arrivals_ = 0;           // handled, for improve_every
  int searches_started_ = 0;
  // Raised while update() solves (with the pause on); the background search
  // waits while it is.
  std::shared_ptr<std::atomic<bool>> solving_ = std::make_shared<std::atomic<bool>>(false);
  std::future<Improvement> improvement_;
};

}  // namespace rumex::mission
