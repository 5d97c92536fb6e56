// The two stages of a detour: a lattice search that finds a free chain, and
// a refinement that shortens it. Internal to rumex::detour.
#pragma once

#include <cstddef>
#include <vector>

#include "rumex/detour/detour.hpp"

namespace rumex::detour {

// SearchLimits with every default chosen and the search box fixed.
struct Resolved {
  double rho_m = 1.0;
  double cell_m = 0.5;
  int heading_bins = 32;
  double step_m = 0.75;
  double x_min_m = 0.0, y_min_m = 0.0, x_max_m = 0.0, y_max_m = 0.0;  // the search box
  double heuristic_weight = 1.0;
  std::size_t max_expansions = 0;
  int refine_sweeps = 0;
};

Resolved resolve(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                 double rho_m, const SearchLimits& limits);

struct LatticeChain {
  DetourStatus status = DetourStatus::kUnreachable;
  std::vector<dubins::Path> links;  // kFound: a free chain from `from` to `to`
  std::size_t expansions = 0;
};

// True when every lattice pose from which `to` can be reached forward (a
// backward flood of the three primitives, at most `budget` poses) is found,
// none is near `from`, and none is outside the box: the goal sits in a pocket
// the start is not in (a weed close to the fence with its heading pointing
// away from any way in). False means no verdict. This spares the forward
// search the whole box for such goals.
bool goal_is_walled_in(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                       const Resolved& r, std::size_t budget);

// Hybrid A*: poses expanded cheapest g + h first (h: the obstacle-free
// Dubins length to `to`, a lower bound that obeys the triangle inequality),
// each by three free primitives and by a shot (the shortest free Dubins word
// to `to`). Stops when no open pose can beat the best shot found.
LatticeChain lattice_search(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                            const Resolved& r);

// A shorter free chain with the same ends: links replaced by direct ones
// where free (shortcutting), then coordinate descent over the intermediate
// poses (x, y, heading), halving the steps when a sweep finds no gain.
// Never returns a longer chain than it is given.
std::vector<dubins::Path> refine_chain(const freespace::FreeSpace& space, std::vector<dubins::Path> links,
                                       const dubins::Pose& to, const Resolved& r);

}  // namespace rumex::detour
