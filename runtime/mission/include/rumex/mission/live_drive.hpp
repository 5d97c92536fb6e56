// A drive through a field the robot knows only in part (beyond the paper):
// the map it starts from holds a seeded fraction of the true weeds and some
// false detections; a simulated camera shows it each true weed as it comes
// into view and each false one as not there, and the mission (LiveMission)
// re-plans on the way.
//
// The camera: a weed is in view once it lies within sensor_range_m of the
// robot's estimated position and within half the field of view either side
// of its heading (a forward-looking camera over the tool; 120 degrees by
// default). A seen weed's position is its true one (the camera's own error
// is not modelled). A false weed is found absent the same way: in view, and
// nothing there.
#pragma once

#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "rumex/mission/coverage.hpp"
#include "rumex/mission/drive.hpp"
#include "rumex/mission/exploration.hpp"
#include "rumex/mission/field.hpp"
#include "rumex/mission/live_mission.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex/sim/closed_loop.hpp"

namespace rumex::mission {

struct Discovery {
  double known_fraction = 1.0;  // of the true weeds, on the map from the start (at least one)
  double sensor_range_m = 3.0;
  double field_of_view_rad = 2.0 * std::numbers::pi / 3.0;
  // False weeds on the map, per true weed (0.05: one in twenty), placed at
  // random where the robot could stand, inside the weeds' bounding box.
  double false_detections = 0.0;
  std::uint64_t seed = 1;
};

// The map the robot starts from: the known true weeds (field order kept;
// the field's first weed always among them), then the false ones.
struct WeedMap {
  std::vector<dtsp::Weed> weeds;
  std::vector<int> true_index;  // per map weed: its index in field.weeds, -1 for a false one
  std::vector<int> hidden;      // the true weeds not on the map (indices into field.weeds)
};

// Throws std::invalid_argument, naming the field, for a fraction outside
// (0, 1], a negative or non-finite range, field of view or false rate.
WeedMap weed_map(const Field& field, const Discovery& discovery, double robot_radius_m);

struct LiveDrive {
  WeedMap map;
  PlannedTour first_plan;             // the coupled plan of the map, an open path from the start
  std::vector<LiveEvent> log;         // the mission's re-planning log
  std::vector<int> visited_true;      // per visit: the field index of its weed, -1 for a false one
  std::vector<int> added;             // per weed added on the way (mission id map.weeds.size() + k): its field index
  sim::SimulationResult result;
  // Per row of result.log: a background search was under way when the
  // sample's step began (LiveMission::search_under_way), so that one run
  // compares the control steps beside the search with those without it, at
  // the same minutes of a machine whose speed drifts.
  std::vector<bool> beside_search;
  int true_treated = 0;               // true weeds treated within the tolerance (true error)
  int false_visited = 0;              // false weeds the robot stopped on
  int never_seen = 0;                 // true weeds neither on the map nor ever in view
  // Of the fence's inside (or, without a fence, the map's bounding box grown
  // by the camera's range): the share the camera saw, in cells of 0.5 m (or
  // the exploration's).
  double seen_fraction = 0.0;
  double explored_m = 0.0;   // driven on exploration legs
  int exploration_legs = 0;
};

// The background search of drive_live: its options, and at which arrivals
// it starts (LiveMissionSettings::improve, improve_every).
struct BackgroundSearch {
  dtsp::PlanOptions options;
  int every = 1;
};

// Plans the map as an open path from drive.start (default: on the field's
// first weed, facing +x) with `plan` (the coupled method), then drives it
// with a LiveMission and the camera above, the truth being `field`.
// With `improve`, the mission improves the rest of the tour in the
// background (LiveMissionSettings::improve), waiting for each search where
// its result is due, so that the run depends on the seeds only. With
// `explore`, once the tour is empty the robot drives to look at what the
// camera has not seen (mission::Exploration; its follower and free space
// are set here, from `drive` and the field).
LiveDrive drive_live(const rumex_nlp& model, const Field& field, const Discovery& discovery, const PlanSettings& plan,
                     const DriveSettings& drive, const std::optional<BackgroundSearch>& improve = std::nullopt,
                     const std::optional<ExplorationSettings>& explore = std::nullopt);

}  // namespace rumex::mission
