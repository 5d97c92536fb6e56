// The global layer for a field: a tour by one of the planners, as the poses
// and Dubins segments the controller drives, with the Euclidean tour and the
// lower bound beside it, and where the path leaves the geofence or crosses an
// obstacle's clearance. With a fence or obstacles the planners price every
// edge by its free length (rumex::detour), and blocked edges are driven
// along their detours.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/mission/field.hpp"
#include "rumex/mission/geometry.hpp"

namespace rumex::mission {

// kEuclidean: the Euclidean tour's order, each heading toward the next weed,
// Dubins connections: what ignoring the turning radius in planning costs.
// kExact: the coupled problem solved exactly (dtsp::plan_exact), for fields
// of up to about 16 weeds.
enum class Method { kCoupled, kDecoupled, kEuclidean, kExact };
const char* to_string(Method method);

// The plan keeps this margin beyond the robot's radius, metres: the
// controller follows it to within centimetres, and a robot that only drives
// forward, stopped on the fence's or an obstacle's constraint while heading
// into it, has no room left to turn away.
inline constexpr double kPlanMargin_m = 0.1;

struct PlanSettings {
  dtsp::PlanOptions planner;  // planner.open: an open path from its start
  int refine_headings = 80;  // coupled and exact: re-choose headings from this many (0: off)
  // The refinement ends by then, with fewer headings if need be
  // (dtsp::refine_headings); unset: all refine_headings, however long.
  std::optional<std::chrono::steady_clock::time_point> refine_deadline;
  // Coupled and exact: the turning bound (dtsp::turning_bound) of tours
  // through the K candidate headings, after the search and before the
  // refinement, its ascent ended by the deadline if set. Pass the field's
  // Held-Karp bound (FieldReference) to start from it.
  bool turning_bound = false;
  std::optional<double> held_karp_m;
  std::optional<std::chrono::steady_clock::time_point> turning_bound_deadline;
};

// A closed tour: stops[i] is field.weeds[order[i]] with its heading;
// segments[i] runs from stops[i] to stops[i + 1], the last one back to stops[0].
// An open path (start set): segments[0] runs from the start to stops[0],
// segments[i] from stops[i - 1] to stops[i]; it ends on the last stop.
//
// Where the plain Dubins segment i runs through an obstacle or across the
// fence, detours[i] is the free chain of Dubins paths the robot drives
// instead (from segment i's start to its end, through via poses it passes at
// speed); empty where segment i is free or no detour was found. length_m
// counts what is driven.
struct Tour {
  std::vector<int> order;
  std::vector<dubins::Pose> stops;
  std::vector<dubins::Path> segments;
  double length_m = 0.0;
  std::optional<dubins::Pose> start;
  std::vector<std::vector<dubins::Path>> detours;  // empty, or one per segment
  bool closed() const { return !start; }
  // What is driven for segment i: its detour, or the segment alone.
  std::vector<dubins::Path> leg(std::size_t i) const;
  // Every leg in order: the whole driven geometry.
  std::vector<dubins::Path> driven_paths() const;
};

// The tour through these stops, in this order, for turning radius rho; an
// open path from `start` if given.
Tour tour_through(const std::vector<int>& order, const std::vector<dubins::Pose>& stops, double turning_radius_m,
                  const std::optional<dubins::Pose>& start = std::nullopt);

// Where a closed tour is entered from a start pose: the stop the shortest
// Dubins path from it reaches (the drive and the baselines' open plans both
// use this rule).
std::size_t entry_stop(const std::vector<dubins::Pose>& stops, const dubins::Pose& start, double turning_radius_m);

struct ObstacleCrossing {
  int obstacle = 0;  // index into field.obstacles
  Stretch stretch;
};

struct PlannedTour {
  Method method = Method::kCoupled;
  Tour tour;
  double seconds = 0.0;
  std::vector<dtsp::PhaseSeconds> phases;  // of plan_field: the planner's, refinement, detours, checks
  int fine_headings = 0;                   // the refinement's headings per weed (0: none)
  // The planner's own plan at its K headings, before the refinement (the
  // tour's length where there is none).
  double search_length_m = 0.0;
  int search_headings = 0;  // that K
  // With PlanSettings::turning_bound: no tour through the K candidate
  // headings is shorter (so search_length_m is at least this); a refined
  // tour, at finer headings, may be. Unset where the deadline came before
  // the bound had its lengths (dtsp::TurningBound::charged).
  std::optional<double> turning_bound_m;
  std::vector<Stretch> outside_fence;           // empty without a boundary
  std::vector<ObstacleCrossing> through_obstacles;  // clearance: the robot radius
};

struct FieldReference {
  double euclidean_tour_m = 0.0;
  double lower_bound_m = 0.0;  // Held-Karp: no closed tour is shorter
  // The Euclidean tour itself: pass it as PlanSettings::planner.euclidean_order
  // so that plan_field does not compute it again for every method.
  std::vector<int> euclidean_order;
};

// The Euclidean tour and the Held-Karp bound (its ascent ends after
// bound_seconds if given: a weaker bound, never an invalid one); `phases`,
// if given, gets their seconds.
FieldReference reference_lengths(const Field& field, std::optional<double> bound_seconds = std::nullopt,
                                 dtsp::PhaseClock* phases = nullptr);

// Throws std::invalid_argument for an unusable field or settings.
PlannedTour plan_field(const Field& field, Method method, const PlanSettings& settings, double robot_radius_m);

// The fence and obstacle checks alone, for a tour read from a file.
void check_against_field(const Field& field, double robot_radius_m, PlannedTour& planned);

// The least margin a detour keeps: where none keeping kPlanMargin_m is
// found, and for the follower's own detours from a robot pushed close to
// something.
inline constexpr double kTightMargin_m = 0.03;
// The fence and obstacles as the planners see them: for a disc of the
// robot's radius plus kPlanMargin_m.
freespace::FreeSpace planning_space(const Field& field, double robot_radius_m);
// Each segment of `tour` without a detour whose Dubins path is blocked in
// planning_space gets the detour plan_field would give it (the same search,
// so a tour read back from tour.csv drives what `rumex plan` wrote), or one
// keeping kTightMargin_m where none keeps the plan's margin, and
// tour.length_m counts it; a segment no detour is found for stays as it is.
void add_detours(const Field& field, double robot_radius_m, double turning_radius_m, Tour& tour);

}  // namespace rumex::mission
