// The paper's robot: a unicycle (differential drive) with inputs v and omega.
#pragma once

#include "ocp/multiple_shooting.hpp"

namespace rumex::models {

// State [x, y, heading], input [v, omega]; Q, R, q_s, r_min, du_max as
// parameters with the paper's values as defaults.
ShootingModel unicycle_model();

rumex::gen::NlpProblem unicycle_nmpc(const ShootingSettings& settings = {});

}  // namespace rumex::models
