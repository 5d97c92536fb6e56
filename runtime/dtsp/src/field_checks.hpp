// Input checks shared by the planners.
#pragma once

#include <cmath>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

// Throws std::invalid_argument naming the weed or option that is wrong.
void check_field(const std::vector<Weed>& weeds);
void check_options(const PlanOptions& options);

// sqrt, not std::hypot: field coordinates are far from overflow, and hypot's
// care made it 75 % of a 2000-weed Euclidean tour and bound. Inline: the
// bound calls it n^2 times per iteration.
inline double distance(const Weed& a, const Weed& b) {
  const double dx = a.x_m - b.x_m, dy = a.y_m - b.y_m;
  return std::sqrt(dx * dx + dy * dy);
}

// PlanOptions::euclidean_order if given (checked to be a permutation of the
// weeds), else the Euclidean tour's order computed now.
std::vector<int> euclidean_order(const std::vector<Weed>& weeds, const PlanOptions& o);

// Throws std::invalid_argument, naming the option `what`, unless `order`
// holds each of 0 .. weeds - 1 exactly once.
void check_permutation(const std::vector<int>& order, std::size_t weeds, const char* what);

}  // namespace rumex::dtsp::detail
