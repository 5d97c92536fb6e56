// Input checks shared by the planners.
#pragma once

#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

// Throws std::invalid_argument naming the weed or option that is wrong.
void check_field(const std::vector<Weed>& weeds);
void check_options(const PlanOptions& options);

double distance(const Weed& a, const Weed& b);

}  // namespace rumex::dtsp::detail
