// The global planner (Ghorab & Lorenzen, Sec. "DTSP Algorithm"): the order in
// which to visit the weeds and the heading at each, so that the closed tour of
// Dubins paths is short. Three methods side by side:
//   coupled    K candidate headings per weed (Le Ny), order and headings chosen
//              together by local search on the generalized TSP;
//   decoupled  Euclidean TSP order, then headings by the Alternating Algorithm
//              (Savla, Frazzoli & Bullo 2005);
//   euclidean  the straight-line tour, a lower reference with no headings.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "rumex/dtsp/phase_clock.hpp"
#include "rumex/dubins/dubins.hpp"

namespace rumex::dtsp {

class FreeSpaceLengths;  // free_space_lengths.hpp

struct Weed {
  double x_m = 0.0;
  double y_m = 0.0;
};

// An open path instead of the closed tour: it starts where the robot stands
// and ends on the last weed, or drives on to `end` if given.
struct OpenEnds {
  dubins::Pose start;
  std::optional<dubins::Pose> end;
};

struct PlanOptions {
  double turning_radius_m = 0.5;
  int headings = 10;        // K, candidate headings k 2 pi / K per weed
  std::uint64_t seed = 1;   // the perturbations of the coupled search
  // The coupled search's kicks (a double bridge, then the local search
  // around its cuts) stop after this many rounds of them in a row found
  // nothing shorter, a round being one kick per five weeds (30 at 150
  // weeds: about the work of one local search of the whole tour): on dense
  // clustered fields improvements still come after thousands of failed
  // kicks, on sparse ones the search ends soon after its last one. Without
  // a population only (below).
  int rounds = 1000;
  // Beyond the paper: instead of one tour's kicks, a population of this
  // many tours (memetic search): the first is the tour the kicks would
  // start from, the others that tour kicked apart; then children of two
  // members (a stretch of one, the rest in the other's order), each
  // searched and kicked until seven rounds in a row find nothing, a child
  // replacing the longest member when it is shorter. On dense clustered
  // fields one tour's kicks end in a funnel that a population leaves
  // (benchmarks/RESULTS.md, "The search on dense clustered fields"). 0 or
  // 1: one tour, ended by `rounds`.
  int population = 0;
  // With a population: the search ends after this many children in a row
  // left the shortest member as it was (or at the time limit).
  int generations = 200;
  // Remove-and-reinsert rounds before the kicks (-1: 100 per weed, at least
  // 10 000); they stop at 60 % of what the set-up left of the time limit.
  int removal_rounds = -1;
  double time_limit_s = 5;  // stops the rounds early (then results depend on speed)
  // 2: the coupled search's set-up on both cores and two searches, seeds
  // seed and seed + 1, one per core. 1: everything on the calling thread,
  // one search (a search in the background while the controller has the
  // other core: mission::LiveMission).
  int threads = 2;
  // Unset: the closed tour (the paper's). Set: the open path from start.
  std::optional<OpenEnds> open;
  // The Euclidean tour's order of these weeds, if already computed (it is
  // the coupled search's start and the decoupled plan's order); empty:
  // computed here. At 2000 weeds it takes 2.5 s, so callers planning
  // several ways compute it once (mission::reference_lengths does).
  std::vector<int> euclidean_order;
  // Set: the coupled search starts from this order of the weeds (of an open
  // plan, the path's after its start) instead of the Euclidean tour, with
  // the headings its first DP chooses: to improve a tour that is good
  // already (mission::LiveMission's background search, which would
  // otherwise start over from the straight-line order). Empty: the
  // Euclidean tour.
  std::vector<int> start_order;
  // Called once per round of the coupled search: seconds so far, best length so far.
  std::function<void(double elapsed_s, double best_length_m)> progress;
  // Set: called at each of the search's clock reads (every kick, every 16
  // remove-and-reinsert rounds, inside the local searches), on the search's
  // thread. It may block; the time it blocks is left out of time_limit_s, so
  // a search paused by its caller ends as one that was not. For a search
  // that shares the machine with a real-time task and lets it run alone (the
  // background search of mission::LiveMission waits while the controller
  // solves). The Dubins costs of the set-up pause too, between weeds (the
  // neighbour lists do not). Needs threads = 1.
  std::function<void()> pause_point;
  // Unset: every edge costs its plain Dubins length (the paper's). Set: an
  // edge whose Dubins path is blocked costs its detour (searched when the
  // planner first asks for that edge, then kept), in the coupled and exact
  // searches, the decoupled plan's length and every Plan::length_m; where no
  // obstacle binds, the plans are the same to the bit. The Euclidean tour and
  // its order (the coupled search's start, the decoupled order) stay
  // straight-line; refine_headings takes the free space as its own argument.
  std::shared_ptr<const FreeSpaceLengths> free_space;
};

// A closed tour: visit weeds[order[0]], weeds[order[1]], ... and back, with
// heading headings_rad[i] at the i-th visited weed. An open plan (closed ==
// false) starts at its OpenEnds::start, visits the weeds in order and ends on
// the last one (or at OpenEnds::end).
struct Plan {
  std::vector<int> order;
  std::vector<double> headings_rad;
  double length_m = 0.0;  // the Dubins tour or path through exactly these poses
  bool closed = true;
  // The headings per weed refine_headings chose these from; 0: not refined
  // (the search's K).
  int fine_headings = 0;
  // Where plan_coupled's time went (neighbour lists, Dubins costs, first
  // local search, search); empty for the other planners.
  std::vector<PhaseSeconds> phases = {};
};

// While one lives, the planners called on the thread that made it (the
// coupled search, refine_headings, the bounds) keep to that thread instead
// of splitting their work over both cores: for planning beside a real-time
// task that has the other core (mission::LiveMission's background search).
// PlanOptions::threads = 1 does the same for plan_coupled alone.
class OneCoreScope {
 public:
  OneCoreScope();
  ~OneCoreScope();
  OneCoreScope(const OneCoreScope&) = delete;
  OneCoreScope& operator=(const OneCoreScope&) = delete;

 private:
  bool previous_;
};

// Beyond the paper: the best headings for the plan's fixed order from a much
// finer set (fine_headings per weed, spaced 2 pi / fine_headings), by dynamic
// programming around the cycle. The result is never longer than `plan`
// through the same poses (its length computed here; plan.length_m is not
// read): where the fine set does not beat it (fewer headings than the
// plan's K, or no multiple of them), `plan` itself is returned.
// For an open plan pass its ends: the DP then runs along the path.
// With `free_space` (may be null) a fine heading pair whose plain Dubins path
// is blocked is not a candidate (no detours are searched for the n fine^2
// pairs), each weed keeps the plan's own heading as one more candidate, and
// lengths count detours.
// Closed tours of more than 1000 weeds: the cycle cut at its first weed,
// which keeps its heading (O(n k^2) instead of O(n k^3)).
// With a `deadline`, fine_headings shrinks to what the time left allows
// (timed on the first pairs), the plan's own headings stay candidates, and
// where the deadline comes anyway the plan is returned as it is;
// Plan::fine_headings says what was used.
// `pause_point` (may be empty) is called before each weed's pair lengths
// (and, with a deadline, before each weed of the timing probe), as
// PlanOptions::pause_point is in the search, and may block; the deadline is
// wall time and counts what it blocked. With a pause point the refinement
// must run on one core (inside a OneCoreScope; std::invalid_argument
// otherwise), so that all of it stands still.
Plan refine_headings(const std::vector<Weed>& weeds, const Plan& plan, int fine_headings, double turning_radius_m,
                     const std::optional<OpenEnds>& open = std::nullopt, const FreeSpaceLengths* free_space = nullptr,
                     std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt,
                     const std::function<void()>& pause_point = {});

// Closed Dubins tour length through the given poses; with `free_space`
// (may be null), blocked edges count their detours.
double dubins_tour_length(const std::vector<Weed>& weeds, const std::vector<int>& order,
                          const std::vector<double>& headings_rad, double turning_radius_m,
                          const FreeSpaceLengths* free_space = nullptr);
// Open Dubins path length: start, the given poses in order, then end if set.
double dubins_path_length(const std::vector<Weed>& weeds, const std::vector<int>& order,
                          const std::vector<double>& headings_rad, double turning_radius_m, const OpenEnds& ends,
                          const FreeSpaceLengths* free_space = nullptr);

// The largest coordinate magnitude a field may have, metres. A local frame
// of a field on Earth needs less: it admits raw UTM eastings and northings
// (at most 10 000 km), while squared distances stay far from overflow and a
// double still resolves 2 nm at this magnitude.
inline constexpr double kMaxCoordinate_m = 1e7;

// Throws std::invalid_argument for fewer than 2 weeds, non-finite
// coordinates or beyond kMaxCoordinate_m, duplicate weeds, a non-positive
// radius or K < 1.
Plan plan_coupled(const std::vector<Weed>& weeds, const PlanOptions& options);
// The paper's baseline: the Euclidean order, headings by the Alternating
// Algorithm. With free space, a weed whose Alternating heading leaves one
// of its edges with no free way takes, of the K headings and its own turned
// round, the one with the shortest two edges (beyond the paper: else the
// baseline would not be drivable among obstacles).
Plan plan_decoupled(const std::vector<Weed>& weeds, const PlanOptions& options);
// The Euclidean tour with each heading along the edge leaving the weed: the
// order a robot without a turning radius would drive (length_m unset).
Plan plan_euclidean(const std::vector<Weed>& weeds, const PlanOptions& options);

// The exact optimum of the coupled problem (the generalized TSP on K
// headings per weed; closed, or open with options.open), by dynamic
// programming over subsets of weeds (Held-Karp with a heading per weed):
// 2^n n K entries of memory, 2^n n^2 K^3 steps. No heuristic and no seed: the
// yardstick for the coupled search on fields too big to brute-force, and the
// plan for a handful of weeds. Throws std::invalid_argument beyond
// kMostExactWeeds weeds or kMostExactStates table entries (512 MiB of doubles;
// 16 weeds at K = 10 need 5 M entries and about 4 s), and as plan_coupled.
inline constexpr int kMostExactWeeds = 20;
inline constexpr double kMostExactStates = 1 << 26;
Plan plan_exact(const std::vector<Weed>& weeds, const PlanOptions& options);

struct EuclideanTour {
  std::vector<int> order;
  double length_m = 0.0;
};
// 2-opt and Or-opt from a nearest-neighbour start.
EuclideanTour euclidean_tour(const std::vector<Weed>& weeds);

// Held-Karp 1-tree bound of the Euclidean instance by subgradient ascent: no
// closed tour through the weeds, Dubins or not, is shorter. The ascent aims
// its steps at the length of a known tour: the Euclidean tour's, computed
// here unless given as tour_length_m. Beyond 1000 weeds the ascent's 1-trees
// use candidate edges only (each weed's 10 nearest and the minimum spanning
// tree's), O(n log n) a step, and the bound is one exact O(n^2) 1-tree at
// the best penalties found. The ascent stops at `deadline` if given (after
// its first 1-tree, the minimum spanning tree's): the bound is then weaker,
// never invalid.
double held_karp_bound(const std::vector<Weed>& weeds, int iterations = 300,
                       std::optional<double> tour_length_m = std::nullopt,
                       std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);

}  // namespace rumex::dtsp
