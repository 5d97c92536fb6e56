// The tour while the robot drives it (beyond the paper, which plans once):
// the weeds still to visit as an open path from the robot, changed by what
// the robot finds on the way. A weed its camera sees is inserted where it
// lengthens the path least, with its best heading, and the headings around
// it are re-chosen; a mapped weed that is not there is dropped; a treated one
// leaves. The stop the robot is driving to now is never moved nor turned, so
// the segment under the controller stays what it is: every change lands
// after it, and takes effect at a segment's end.
//
//   dtsp::LiveTour live(weeds, plan, options);
//   const int id = live.add_weed({3.2, 4.1});   // seen by the camera
//   live.remove_weed(7);                        // mapped, but not there
//   live.weed_done(live.stops().front().id);    // treated: on to the next
//
// Costs, for the robot's loop: an insertion reads the Dubins lengths of the
// edges at the new weed's `places` nearest stops at K headings and a path DP
// over 2 repair_reach + 1 stops, plus O(n) scans (the nearest stops, the
// weeds within 1 mm); among obstacles the edges it prices exactly may each
// search a detour the first time (live_tour_bench).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"

namespace rumex::dtsp {

struct LiveStop {
  int id = 0;  // the weed's: its index in the planned field, then numbered on as weeds are added
  Weed weed;
  double heading_rad = 0.0;
  dubins::Pose pose() const { return {weed.x_m, weed.y_m, heading_rad}; }
};

struct LiveTourOptions {
  double turning_radius_m = 0.55;  // of every edge: the plan's radius
  int headings = 10;               // an inserted weed's candidates, k 2 pi / K (and, with their own, its neighbours')
  int places = 24;                 // an insertion tries the edges into and out of this many nearest stops
  int repair_reach = 2;            // stops either side of an inserted weed whose headings are chosen again
  // Where the path ends after its last weed (a closed tour's return to its
  // first weed, or a gate); unset: on the last weed.
  std::optional<dubins::Pose> end;
  // Set: edges are priced by their free length (a detour's where the plain
  // Dubins path is blocked), and a weed added inside the clearance of an
  // obstacle or outside the fence is refused. Null: plain Dubins lengths.
  std::shared_ptr<const FreeSpaceLengths> free_space;
};

class LiveTour {
 public:
  // The plan's weeds in its order and at its headings, weeds[i] with id i;
  // a closed plan is driven as an open path from its first weed (set
  // options.end to its first stop to keep the return). Throws
  // std::invalid_argument for a plan that is not a tour of these weeds, or
  // options out of range.
  LiveTour(const std::vector<Weed>& weeds, const Plan& plan, LiveTourOptions options = {});

  // Puts a new weed where it adds least to the path: into any edge after
  // the first stop (the one driven to now) at the best of K headings, or
  // after the last stop; then re-chooses the headings of repair_reach stops
  // either side (each keeps its own heading as a candidate, so the repair
  // never lengthens the path). Into an empty tour it becomes the only stop.
  // Returns the new weed's id. Throws std::invalid_argument for a
  // non-finite position, one beyond kMaxCoordinate_m, within 1 mm of a weed
  // still in the tour or treated (weed_done), or (with free_space) where
  // the robot cannot stand.
  int add_weed(const Weed& weed);
  // Takes a weed out of the tour (not there after all): its neighbours are
  // joined directly. Removing the first stop changes the segment being
  // driven: the caller re-enters from the robot's pose. Throws
  // std::invalid_argument for an id not in the tour.
  void remove_weed(int id);
  // The weed was treated (or given up): it leaves the tour, and a weed
  // seen again where it stood is refused by add_weed.
  void weed_done(int id);
  // Adopts another order of the same weeds (a search in the background) if
  // it is shorter, and says whether it did. `better` must hold exactly the
  // tour's ids with the same first stop at the same heading; throws
  // std::invalid_argument otherwise, and the tour is left as it was. The
  // weeds' positions are the tour's (better's are not read).
  bool adopt(std::vector<LiveStop> better);
  // adopt for a plan made from an earlier state of the tour (a search that
  // ran while the camera found weeds and found others absent): its weeds no
  // longer in the tour are left out, the tour's weeds it lacks are put in
  // as add_weed puts a new one (in the tour's order), and the result is
  // adopted if it is shorter. Its first stop must be the tour's, at the same
  // heading; throws std::invalid_argument otherwise, or for a plan that
  // holds a weed twice or a non-finite heading, and the tour is left as it
  // was.
  bool adopt_rebased(const std::vector<LiveStop>& earlier);

  // The weeds still to visit, in order; front() is the one driven to now.
  const std::vector<LiveStop>& stops() const { return stops_; }
  bool empty() const { return stops_.empty(); }
  bool contains(int id) const;
  // The path's length through every stop (and to the end, if set), from
  // `robot` if given, else from the first stop.
  double length_m(const std::optional<dubins::Pose>& robot = std::nullopt) const;
  const LiveTourOptions& options() const { return options_; }

 private:
  double edge_m(const dubins::Pose& from, const dubins::Pose& to) const;
  double length_of(const std::vector<LiveStop>& stops, const std::optional<dubins::Pose>& robot) const;
  // The plain Dubins length: never more than edge_m, so a bound for it.
  double plain_m(const dubins::Pose& from, const dubins::Pose& to) const;
  // Puts `stop` (its id and weed; its heading is chosen) where it adds
  // least, after the first stop, and repairs the headings around it.
  void insert_stop(const LiveStop& stop);
  // Best headings for stops [first, last] between the fixed poses around them.
  void repair_headings(int first, int last);
  std::size_t position_of(int id) const;  // throws for an id not in the tour

  LiveTourOptions options_;
  std::vector<LiveStop> stops_;
  std::vector<LiveStop> done_;  // treated or given up, in that order
  int next_id_ = 0;
};

}  // namespace rumex::dtsp
