#include "bicycle.hpp"

#include "ocp/tracking_cost.hpp"

namespace rumex::models {

using rumex::gen::Expr;
using rumex::gen::kInfinity;

namespace {

// Rear axle to front axle. A constant, not a parameter: the ODE, which
// simulators integrate, takes only the state and the input.
constexpr double kWheelbase_m = 1.0;

}  // namespace

ShootingModel bicycle_model() {
  ShootingModel m;
  m.name = "bicycle";
  m.nx = 4;
  m.nu = 2;
  // Forward only, at most 0.5 m/s; the steering angle turns at most
  // 0.5 rad/s (a full lock of 0.59 rad, below, takes 1.2 s).
  m.input_lower = {0.0, -0.5};
  m.input_upper = {0.5, 0.5};
  // The turning rows bound tan(steer), which repeats every pi: the box
  // keeps the steering angle on the branch through straight ahead.
  m.state_lower = {-kInfinity, -kInfinity, -kInfinity, -1.2};
  m.state_upper = {kInfinity, kInfinity, kInfinity, 1.2};
  m.state_names = {"x", "y", "heading", "steer"};
  m.state_units = {"m", "m", "rad", "rad"};
  m.input_names = {"v", "steer_rate"};
  m.input_units = {"m/s", "rad/s"};
  m.speed_input = 0;
  m.parameters = {{"Q", {0.1, 0.1, 0.01}, "weights on the x, y, heading errors"},
                  {"R", {0.1, 1.0}, "weights on the inputs v, steer_rate"},
                  {"q_s", {1e4}, "weight of the offset cost q_s (1 - s)^2"},
                  // The tightest turn: wheelbase / tan(steer) >= r_min, i.e. a
                  // steering lock of atan(1 / 1.5) = 0.59 rad.
                  {"r_min", {1.5}, "the tightest turning radius, m"},
                  {"du_max", {0.05, 0.05}, "the most v (m/s) and steer_rate (rad/s) change per sample"}};
  const std::vector<ParameterBlock> cost_shape = cost_shape_parameters();
  m.parameters.insert(m.parameters.end(), cost_shape.begin(), cost_shape.end());

  m.dynamics = [](const Vec& x, const Vec& u) {
    return Vec{u[0] * cos(x[2]), u[0] * sin(x[2]), u[0] * tan(x[3]) / kWheelbase_m, u[1]};
  };
  // The unicycle's cost, R on (v, steer_rate) (models/ocp/tracking_cost.hpp).
  m.stage_cost = pose_and_input_cost;
  m.offset_cost = [](Expr s, const ParameterView& p) { return p("q_s")[0] * square(1.0 - s) + progress_reward(s, p); };
  m.stage_constraints = [](const Vec&, const Vec& u, const Vec& u_before, const ParameterView& p) {
    return std::vector<Row>{
        {(u[0] - u_before[0]) / p("du_max")[0], -1.0, 1.0, RUMEX_ROW_INPUT_RATE},
        {(u[1] - u_before[1]) / p("du_max")[1], -1.0, 1.0, RUMEX_ROW_INPUT_RATE},
    };
  };
  // |tan(steer)| <= wheelbase / r_min on every predicted state, as two rows.
  m.state_constraints = [](const Vec& x, const ParameterView& p) {
    const Expr reach = p("r_min")[0] * tan(x[3]);
    return std::vector<Row>{{kWheelbase_m - reach, 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS},
                            {kWheelbase_m + reach, 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS}};
  };
  // As the unicycle: at x(N) the robot can come to rest within a sample.
  m.terminal_constraints = [](const Vec&, const Vec& u_last, const ParameterView& p) {
    return std::vector<Row>{{u_last[0] / p("du_max")[0], -1.0, 1.0, RUMEX_ROW_STOP}};
  };
  return m;
}

}  // namespace rumex::models
