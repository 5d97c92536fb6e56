// --fault KIND:FROM_S[:DURATION_S[:JUMP_M]]: a fault for the simulated robot
// to go through (sim::Fault), e.g. "dropout:20:1" (no fixes from t = 20 s for
// 1 s), "pose_jump:35::0.5" (the robot displaced by 0.5 m at t = 35 s) or
// "slow_solver:0:600:4" (every solve of the first 600 s cut after 4 iterations).
#pragma once

#include <string>

#include "rumex/sim/faults.hpp"

namespace rumex::cli {

// Throws std::invalid_argument naming --fault and what is wrong.
sim::Fault parse_fault(const std::string& text);

}  // namespace rumex::cli
