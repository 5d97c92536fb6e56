// Detours: a short collision-free, curvature-bounded path between two poses
// for when the plain Dubins path between them is blocked, as a chain of
// Dubins paths each checked free exactly by a FreeSpace.
//
// Method: hybrid A* over (x, y, heading) with analytic Dubins shots, then
// shortcutting and a coordinate descent over the poses between the chain's
// paths. Not a tangent graph over inflated obstacles: with a turning radius
// comparable to the gaps and clearances, tangent points are poses the robot
// cannot turn at, and a non-convex fence has no useful tangents at all. The
// lattice sees fence, gaps, pockets and turning radius through the one exact
// check; each expanded pose also tries all six Dubins words to the goal
// (shortest first), and with the obstacle-free Dubins length as heuristic
// (a lower bound obeying the triangle inequality) the search stops as soon
// as no open pose can beat the best free shot. The descent then removes most
// of the lattice's cell and heading quantisation. A free plain Dubins path
// is returned unchanged, before any search.
#pragma once

#include <cstddef>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"

namespace rumex::detour {

// Resolution and bounds of the search. Zeros choose from the turning radius.
struct SearchLimits {
  // Position cell edge, metres (0: cell_size_rho turning radii). A cell
  // keeps only its cheapest pose per heading bin.
  double cell_size_m = 0.0;
  double cell_size_rho = 0.5;
  // Heading bins over a full turn, >= 8.
  int heading_bins = 32;
  // Arc length of the motion primitives (left arc, straight, right arc), metres (0: 1.5 cells).
  double step_m = 0.0;
  // The search stays inside the box around the two poses grown by this much,
  // metres (0: 6 rho + half the distance between the poses), clipped to the
  // box around the fence when there is one.
  double margin_m = 0.0;
  // Weight w >= 1 on the heuristic: poses are expanded by g + w h. Above 1
  // the search reaches a first shot in fewer poses and may stop at a chain
  // up to w times the lattice's shortest (before the descent).
  double heuristic_weight = 1.0;
  // Poses expanded before the search gives up, keeping the best detour found so far if any.
  std::size_t max_expansions = 60000;
  // Sweeps of the descent over intermediate poses after shortcutting (0: none).
  int refine_sweeps = 40;
};

enum class DetourStatus {
  kFound,         // a free chain from `from` to `to`
  kStartBlocked,  // the robot disc at `from` is in contact: nothing can start there
  kGoalBlocked,   // the robot disc at `to` is in contact
  // Every lattice pose inside the search box that the start reaches was
  // expanded and none connects; or a backward search from the goal (at most
  // max_expansions / 10 poses) found all the poses that reach it, and the
  // start is not among them (a goal in a pocket, e.g. near the fence facing
  // away from any way in).
  kUnreachable,
  kLimitReached,  // max_expansions were spent before any connection was found
};
const char* to_string(DetourStatus status);

struct Detour {
  DetourStatus status = DetourStatus::kUnreachable;
  // kFound: paths[0].start is `from`, paths.back().end() is `to` (up to the
  // Dubins closed forms' rounding, < 1e-9 m), each path's end is the next
  // one's start, each is free. Empty otherwise.
  std::vector<dubins::Path> paths;
  double length_m = 0.0;  // sum of the paths' lengths; +infinity unless kFound
  std::size_t expansions = 0;  // poses the search expanded (0 when the plain Dubins path is free)

  bool found() const { return status == DetourStatus::kFound; }
};

// The shortest free chain from `from` to `to` this search finds. When the
// shortest Dubins path is free it is returned alone, bit for bit. Same inputs,
// same result (no clocks, no randomness, no pointer order). Keeps no state:
// any number of threads may call it at once on one shared FreeSpace.
// turning_radius_m > 0 (metres); throws std::invalid_argument for a
// non-positive or non-finite radius, a non-finite pose, or limits out of range.
Detour find_detour(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                   double turning_radius_m, const SearchLimits& limits = {});

}  // namespace rumex::detour
