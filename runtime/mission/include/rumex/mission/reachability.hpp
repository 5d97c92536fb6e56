// Which weeds a forward-only robot with a bounded turning radius cannot reach
// and leave again from the rest of the field: decided before any tour is
// planned, in the free space the planner prices its edges in.
#pragma once

#include <vector>

#include "rumex/detour/detour.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::mission {

enum class Unreachable {
  kNoRoom,        // the robot disc, with the plan's margin, does not fit on the weed
  kNoPath,        // every search for a way in or out ended without one
  kSearchGaveUp,  // no way was found, but at least one search spent its limit first
};
const char* to_string(Unreachable why);

struct UnreachableWeed {
  int weed = 0;  // index into field.weeds
  Unreachable why = Unreachable::kNoPath;
};

// The weeds no closed tour can visit, in index order; empty for a field
// without fence and obstacles.
//
// A weed counts as reachable when one of its `headings` poses (k 2 pi / K,
// as the planner's candidates) can be driven to from the reference and back
// to it, forward only, with turning radius `turning_radius_m`, in the free
// space of a disc of robot_radius_m plus the plan's margin (kPlanMargin_m).
// The reference is the weed with the most room around it. Most weeds are
// proven reachable by a free plain Dubins path in from, and one back to, an
// already reachable neighbour; only the rest cost detour searches
// (rumex::detour with `limits`), from and to the nearest reachable weed.
// A weed with no way found is kNoPath when every search proved it (within
// its search box and lattice) and kSearchGaveUp when some search spent its
// limit. Deterministic; throws std::invalid_argument for a non-positive
// radius or headings < 1.
std::vector<UnreachableWeed> unreachable_weeds(const Field& field, double turning_radius_m, double robot_radius_m,
                                               int headings, const detour::SearchLimits& limits);

}  // namespace rumex::mission
