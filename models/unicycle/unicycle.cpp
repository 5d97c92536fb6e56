#include "unicycle.hpp"

#include "ocp/distance_pull.hpp"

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
  m.parameters = {{"Q", {0.1, 0.1, 0.01}},
                  {"R", {0.1, 1.0}},
                  {"q_s", {1e4}},
                  {"r_min", {0.5}},
                  {"du_max", {0.05, 0.19}},  // u_max / 10 per step
                  {"quadratic_weight", {1e-3}},
                  {"distance_weight", {kDistanceWeight}},
                  {"distance_smoothing", {kDistanceSmoothing_m}},
                  {"progress_weight", {kProgressWeight}}};

  m.dynamics = [](const Vec& x, const Vec& u) { return Vec{u[0] * cos(x[2]), u[0] * sin(x[2]), u[1]}; };
  // l = ||x - p(s)||_Q^4 + ||u||_R^4 (the paper) + w (||x - p(s)||_Q^2 + ||u||_R^2)
  //     + w_d (sqrt(|pos - p(s)|^2 + d^2) - d).
  // The quartic terms have a zero Hessian at the target and at rest: the pull
  // vanishes as the robot nears p(1), it creeps, and Ipopt's iterations climb
  // there. A small quadratic term (w = 1e-3, a few percent of the quartic at
  // half a metre) keeps the curvature and barely changes the paper's behaviour
  // away from the target. The distance term (w_d = 3, d = 5 cm), with the
  // progress reward on s in the offset cost, is what ends the crawl (issue
  // 17): see models/ocp/distance_pull.hpp. w = w_d = w_p = 0 restores the
  // paper's cost exactly.
  m.stage_cost = [](const Vec& x, const Vec& u, const SymbolicPose& ref, const ParameterView& p) {
    const Expr ex = x[0] - ref.x, ey = x[1] - ref.y, eh = x[2] - ref.heading;
    const Expr state = p("Q")[0] * square(ex) + p("Q")[1] * square(ey) + p("Q")[2] * square(eh);
    const Expr input = p("R")[0] * square(u[0]) + p("R")[1] * square(u[1]);
    return square(state) + square(input) + p("quadratic_weight")[0] * (state + input) + distance_pull(ex, ey, p);
  };
  m.offset_cost = [](Expr s, const ParameterView& p) { return p("q_s")[0] * square(1.0 - s) + progress_reward(s, p); };
  m.stage_constraints = [](const Vec&, const Vec& u, const Vec& u_before, const ParameterView& p) {
    const Expr r_min = p("r_min")[0];
    return std::vector<Row>{
        // v >= r_min |omega| as two smooth rows.
        {u[0] - r_min * u[1], 0.0, kInfinity, "turning radius"},
        {u[0] + r_min * u[1], 0.0, kInfinity, "turning radius"},
        // |u(k) - u(k-1)| <= du_max, scaled so the bounds are constants.
        {(u[0] - u_before[0]) / p("du_max")[0], -1.0, 1.0, "input rate"},
        {(u[1] - u_before[1]) / p("du_max")[1], -1.0, 1.0, "input rate"},
    };
  };
  // |u(N-1)| <= du_max: the robot can come to rest at p(s) within the rate
  // limits at the next step, so the OCP stays feasible at rest.
  m.terminal_constraints = [](const Vec&, const Vec& u_last, const ParameterView& p) {
    return std::vector<Row>{{u_last[0] / p("du_max")[0], -1.0, 1.0, "stop within a sample"},
                            {u_last[1] / p("du_max")[1], -1.0, 1.0, "stop within a sample"}};
  };
  return m;
}

rumex::gen::NlpProblem unicycle_nmpc(const ShootingSettings& settings) {
  return transcribe(unicycle_model(), settings);
}

}  // namespace rumex::models
