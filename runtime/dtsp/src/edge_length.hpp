// One edge's length as every planner counts it: plain Dubins, or through free space when the plan has one.
#pragma once

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/dubins/dubins.hpp"

namespace rumex::dtsp::detail {

// free_space may be null: then the plain Dubins length.
inline double edge_length_m(const FreeSpaceLengths* free_space, const dubins::Pose& from, const dubins::Pose& to,
                            double rho_m) {
  return free_space ? free_space->length_m(from, to, rho_m) : dubins::shortest_path(from, to, rho_m).length_m();
}

}  // namespace rumex::dtsp::detail
