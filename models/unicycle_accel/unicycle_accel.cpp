#include "unicycle_accel.hpp"

#include "ocp/distance_pull.hpp"

namespace rumex::models {

using rumex::gen::Expr;
using rumex::gen::kInfinity;

ShootingModel unicycle_accel_model() {
  ShootingModel m;
  m.name = "unicycle_accel";
  m.nx = 5;
  m.nu = 2;
  // The paper's rate limits u_max / 10 per 0.1 s sample, as accelerations.
  m.input_lower = {-0.5, -1.9};
  m.input_upper = {0.5, 1.9};
  // v <= 0.5 m/s and |omega| <= 1.9 rad/s; v >= 0 follows from the turning rows.
  m.state_lower = {-kInfinity, -kInfinity, -kInfinity, -kInfinity, -1.9};
  m.state_upper = {kInfinity, kInfinity, kInfinity, 0.5, 1.9};
  m.state_names = {"x", "y", "heading", "v", "omega"};
  m.state_units = {"m", "m", "rad", "m/s", "rad/s"};
  m.input_names = {"a", "alpha"};
  m.input_units = {"m/s^2", "rad/s^2"};
  m.speed_state = 3;
  m.acceleration_input = 0;
  m.parameters = {{"Q", {0.1, 0.1, 0.01}, "weights on the x, y, heading errors"},
                  {"R", {0.1, 1.0}, "weights on the states v, omega"},
                  {"q_s", {1e4}, "weight of the offset cost q_s (1 - s)^2"},
                  {"r_min", {0.5}, "the tightest turning radius, m"}};
  const std::vector<ParameterBlock> cost_shape = cost_shape_parameters();
  m.parameters.insert(m.parameters.end(), cost_shape.begin(), cost_shape.end());

  m.dynamics = [](const Vec& x, const Vec& u) {
    return Vec{x[3] * cos(x[2]), x[3] * sin(x[2]), x[4], u[0], u[1]};
  };
  // The paper's cost with R on the velocity states, and the distance pull, as
  // in models/unicycle.
  m.stage_cost = [](const Vec& x, const Vec&, const SymbolicPose& ref, const ParameterView& p) {
    const Expr ex = x[0] - ref.x, ey = x[1] - ref.y, eh = x[2] - ref.heading;
    const Expr state = p("Q")[0] * square(ex) + p("Q")[1] * square(ey) + p("Q")[2] * square(eh);
    const Expr velocity = p("R")[0] * square(x[3]) + p("R")[1] * square(x[4]);
    return square(state) + square(velocity) + p("quadratic_weight")[0] * (state + velocity) +
           distance_pull(ex, ey, p);
  };
  m.offset_cost = [](Expr s, const ParameterView& p) { return p("q_s")[0] * square(1.0 - s) + progress_reward(s, p); };
  m.stage_constraints = [](const Vec&, const Vec&, const Vec&, const ParameterView&) { return std::vector<Row>{}; };
  m.state_constraints = [](const Vec& x, const ParameterView& p) {
    const Expr r_min = p("r_min")[0];
    return std::vector<Row>{{x[3] - r_min * x[4], 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS},
                            {x[3] + r_min * x[4], 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS}};
  };
  // At x(N) the robot can brake to rest within one sample.
  m.terminal_constraints = [](const Vec& x_end, const Vec&, const ParameterView&) {
    return std::vector<Row>{{x_end[3], -0.05, 0.05, RUMEX_ROW_STOP}, {x_end[4], -0.19, 0.19, RUMEX_ROW_STOP}};
  };
  return m;
}

rumex::gen::NlpProblem unicycle_accel_nmpc(const ShootingSettings& settings) {
  return transcribe(unicycle_accel_model(), settings);
}

}  // namespace rumex::models
