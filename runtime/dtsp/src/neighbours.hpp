// Each weed's nearest weeds: the candidate lists that keep every local search
// of the planners at O(n m) per sweep instead of O(n^2).
#pragma once

#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

// near[a]: the m weeds nearest to a (fewer if there are fewer), nearest
// first, ties broken by index so that the lists depend on the field only.
std::vector<std::vector<int>> nearest_weeds(const std::vector<Weed>& weeds, int m);

// The coupled search's lists: moves only ever join a weed to one of these,
// which makes a scan O(n m K) instead of O(n^2 K). Each weed's
// kPlanningNeighbours nearest, or up to kMostPlanningNeighbours on dense
// fields, where on average more weeds than that lie within
// kNeighbourRadii turning radii of a weed: there its best successor is
// often a turning loop away (dense clustered fields at rho = 1 m plan 3-5 %
// shorter with 20-24, dense_search_bench). Not beyond kDenseNeighboursUpTo
// weeds: the Dubins costs grow with m, and at 10 000 weeds they are a sixth
// of a 20 s plan already. Every weed gets the same m.
inline constexpr int kPlanningNeighbours = 12;
inline constexpr int kMostPlanningNeighbours = 24;
inline constexpr double kNeighbourRadii = 2.5;
inline constexpr std::size_t kDenseNeighboursUpTo = 2000;
std::vector<std::vector<int>> planning_neighbours(const std::vector<Weed>& weeds, double turning_radius_m);

}  // namespace rumex::dtsp::detail
