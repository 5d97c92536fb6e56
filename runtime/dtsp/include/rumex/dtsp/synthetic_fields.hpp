// Synthetic fields, seeded: for benchmarks, tests and the bundled data. The
// paper's field (150 weeds on 20 m x 60 m) is unpublished; these keep its
// size and density.
#pragma once

#include <cstdint>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp {

// n weeds uniform on a width x height rectangle from (0, 0).
std::vector<Weed> uniform_field(int n, double width_m, double height_m, std::uint64_t seed);

// n weeds in patches of about six within 0.6 m of a patch centre (closer than
// 2 rho for rho = 0.5 m, as dock grows), patch centres uniform on the rectangle.
std::vector<Weed> clustered_field(int n, double width_m, double height_m, std::uint64_t seed);

}  // namespace rumex::dtsp
