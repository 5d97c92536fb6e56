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

// n weeds in patches of six, each uniform on a 1.2 m square around the patch
// centre (as dock grows), patch centres uniform on the rectangle. Two weeds of
// a patch are at most 1.7 m apart: closer than 2 rho for rho = 1 m always, for
// rho = 0.5 m in 88 % of pairs.
std::vector<Weed> clustered_field(int n, double width_m, double height_m, std::uint64_t seed);

// The same at the paper's density: 150 weeds on 20 m x 60 m, the rectangle
// scaled by sqrt(n / 150) for other n (the benchmarks' fields).
std::vector<Weed> uniform_field_at_paper_density(int n, std::uint64_t seed);
std::vector<Weed> clustered_field_at_paper_density(int n, std::uint64_t seed);

}  // namespace rumex::dtsp
