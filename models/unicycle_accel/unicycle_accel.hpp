// The same robot one derivative deeper: v and omega are states, the inputs are
// accelerations. The paper's rate limits become input bounds. This model
// exists to show the "change the model, regenerate" path: it shares the
// transcription, the controller and the simulator with models/unicycle.
#pragma once

#include "ocp/multiple_shooting.hpp"

namespace rumex::models {

// State [x, y, heading, v, omega], input [a, alpha].
ShootingModel unicycle_accel_model();

rumex::gen::NlpProblem unicycle_accel_nmpc(const ShootingSettings& settings = {});

}  // namespace rumex::models
