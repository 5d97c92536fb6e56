// The unicycle moved by one sample of input, for tests that play the robot
// themselves: Euler in 10 substeps, exact enough at the 0.1 s sample.
#pragma once

#include <cmath>
#include <span>
#include <vector>

namespace rumex::test {

// state = (x m, y m, heading rad), input = (v m/s, omega rad/s), held for dt_s.
inline void move_unicycle(std::vector<double>& state, std::span<const double> input, double dt_s) {
  constexpr int kSubsteps = 10;
  const double h = dt_s / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {
    state[0] += h * input[0] * std::cos(state[2]);
    state[1] += h * input[0] * std::sin(state[2]);
    state[2] += h * input[1];
  }
}

}  // namespace rumex::test
