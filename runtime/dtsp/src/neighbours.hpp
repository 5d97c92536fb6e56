// Each weed's nearest weeds: the candidate lists that keep every local search
// of the planners at O(n m) per sweep instead of O(n^2).
#pragma once

#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

// near[a]: the m weeds nearest to a (fewer if there are fewer), nearest
// first, ties broken by index so that the lists depend on the field only.
std::vector<std::vector<int>> nearest_weeds(const std::vector<Weed>& weeds, int m);

}  // namespace rumex::dtsp::detail
