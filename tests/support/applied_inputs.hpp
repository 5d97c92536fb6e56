// The paper's limits on the unicycle's applied inputs, checked sample by
// sample over a simulated run (box, rates, turning radius).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "rumex/sim/closed_loop.hpp"

namespace rumex::test {

inline void check_applied_inputs(const sim::SimulationResult& r) {
  const double v_max = 0.5, w_max = 1.9, r_min = 0.5, dv = 0.05, dw = 0.19, tol = 1e-6;
  std::vector<double> before{0.0, 0.0};
  for (const auto& row : r.log) {
    INFO("t = " << row.t_s << " s, v = " << row.input[0] << ", omega = " << row.input[1]);
    CHECK(row.input[0] <= v_max + tol);
    CHECK(row.input[0] >= -tol);
    CHECK(std::fabs(row.input[1]) <= w_max + tol);
    CHECK(row.input[0] >= r_min * std::fabs(row.input[1]) - tol);
    CHECK(std::fabs(row.input[0] - before[0]) <= dv + tol);
    CHECK(std::fabs(row.input[1] - before[1]) <= dw + tol);
    before = row.input;
  }
}

}  // namespace rumex::test
