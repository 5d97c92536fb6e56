// A car-like robot: the kinematic bicycle, steered through a steering angle
// that turns at a limited rate (the unicycle turns its heading directly).
#pragma once

#include "ocp/multiple_shooting.hpp"

namespace rumex::models {

// State [x, y, heading, steer], input [v, steer_rate], the rear axle as the
// reference point, a wheelbase of 1 m; parameters Q, R, q_s, r_min (1.5 m)
// and du_max next to the shared cost terms.
ShootingModel bicycle_model();

}  // namespace rumex::models
