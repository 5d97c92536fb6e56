#include "unicycle.hpp"

#include "ocp/tracking_cost.hpp"

namespace rumex::models {

using rumex::gen::Expr;
using rumex::gen::kInfinity;

ShootingModel unicycle_model() {
  ShootingModel m;
  m.name = "unicycle";
  m.nx = 3;
  m.nu = 2;
  // 0 <= v <= 0.5 m/s, |omega| <= 1.9 rad/s. The lower bound v >= 0 is left to
  // the turning-radius rows, which imply it: a third active bound at v = omega
  // = 0 would make the active constraint gradients linearly dependent.
  m.input_lower = {-kInfinity, -1.9};
  m.input_upper = {0.5, 1.9};
  m.state_lower = {-kInfinity, -kInfinity, -kInfinity};
  m.state_upper = {kInfinity, kInfinity, kInfinity};
  m.state_names = {"x", "y", "heading"};
  m.state_units = {"m", "m", "rad"};
  m.input_names = {"v", "omega"};
  m.input_units = {"m/s", "rad/s"};
  m.speed_input = 0;
  m.parameters = {{"Q", {0.1, 0.1, 0.01}, "weights on the x, y, heading errors"},
                  {"R", {0.1, 1.0}, "weights on the inputs v, omega"},
                  {"q_s", {1e4}, "weight of the offset cost q_s (1 - s)^2"},
                  {"r_min", {0.5}, "the tightest turning radius, m"},
                  {"du_max", {0.05, 0.19}, "the most v (m/s) and omega (rad/s) change per sample"}};  // u_max / 10
  const std::vector<ParameterBlock> cost_shape = cost_shape_parameters();
  m.parameters.insert(m.parameters.end(), cost_shape.begin(), cost_shape.end());

  m.dynamics = [](const Vec& x, const Vec& u) { return Vec{u[0] * cos(x[2]), u[0] * sin(x[2]), u[1]}; };
  // The paper's quartic cost with the terms that end the crawl onto a weed
  // (models/ocp/tracking_cost.hpp).
  m.stage_cost = pose_and_input_cost;
  m.offset_cost = [](Expr s, const ParameterView& p) { return p("q_s")[0] * square(1.0 - s) + progress_reward(s, p); };
  m.stage_constraints = [](const Vec&, const Vec& u, const Vec& u_before, const ParameterView& p) {
    const Expr r_min = p("r_min")[0];
    return std::vector<Row>{
        // v >= r_min |omega| as two smooth rows.
        {u[0] - r_min * u[1], 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS},
        {u[0] + r_min * u[1], 0.0, kInfinity, RUMEX_ROW_TURNING_RADIUS},
        // |u(k) - u(k-1)| <= du_max, scaled so the bounds are constants.
        {(u[0] - u_before[0]) / p("du_max")[0], -1.0, 1.0, RUMEX_ROW_INPUT_RATE},
        {(u[1] - u_before[1]) / p("du_max")[1], -1.0, 1.0, RUMEX_ROW_INPUT_RATE},
    };
  };
  // |u(N-1)| <= du_max: the robot can come to rest at p(s) within the rate
  // limits at the next step, so the OCP stays feasible at rest.
  m.terminal_constraints = [](const Vec&, const Vec& u_last, const ParameterView& p) {
    return std::vector<Row>{{u_last[0] / p("du_max")[0], -1.0, 1.0, RUMEX_ROW_STOP},
                            {u_last[1] / p("du_max")[1], -1.0, 1.0, RUMEX_ROW_STOP}};
  };
  return m;
}

rumex::gen::NlpProblem unicycle_nmpc(const ShootingSettings& settings) {
  return transcribe(unicycle_model(), settings);
}

}  // namespace rumex::models
