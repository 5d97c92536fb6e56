#include "multiple_shooting.hpp"

#include <array>
#include <stdexcept>

namespace rumex::models {

using rumex::gen::Expr;
using rumex::gen::kInfinity;

const Vec& ParameterView::operator()(const std::string& block) const {
  auto it = blocks_.find(block);
  if (it == blocks_.end()) throw std::invalid_argument("no parameter block named " + block);
  return it->second;
}

Vec rk4_step(const std::function<Vec(const Vec&, const Vec&)>& f, const Vec& x, const Vec& u, double dt) {
  auto shifted = [&](const Vec& k, double h) {
    Vec z(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) z[i] = x[i] + h * k[i];
    return z;
  };
  const Vec k1 = f(x, u), k2 = f(shifted(k1, dt / 2), u), k3 = f(shifted(k2, dt / 2), u), k4 = f(shifted(k3, dt), u);
  Vec next(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) next[i] = x[i] + dt / 6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

namespace {

// The speed is one input, or one state with the input that accelerates it.
void check_speed(const ShootingModel& model) {
  const auto refuse = [&](const std::string& why) { throw std::invalid_argument("model " + model.name + ": " + why); };
  if (model.speed_input && model.speed_state) refuse("give speed_input or speed_state, not both");
  if (model.speed_input && *model.speed_input >= model.nu) refuse("speed_input is not one of its inputs");
  if (model.speed_state && *model.speed_state >= model.nx) refuse("speed_state is not one of its states");
  if (model.speed_state.has_value() != model.acceleration_input.has_value())
    refuse("speed_state needs acceleration_input, and only it");
  if (model.acceleration_input && *model.acceleration_input >= model.nu)
    refuse("acceleration_input is not one of its inputs");
}

}  // namespace

rumex::gen::NlpProblem transcribe(const ShootingModel& model, const ShootingSettings& settings) {
  const std::size_t nx = model.nx, nu = model.nu, N = settings.horizon, slots = settings.obstacle_slots,
                    planes = settings.half_plane_slots;
  if (nx < 3) throw std::invalid_argument("model " + model.name + ": the first three states must be x, y, heading");
  check_speed(model);
  if (N == 0 || settings.rk4_substeps < 1 || !(settings.dt_s > 0))
    throw std::invalid_argument("model " + model.name + ": horizon, substeps and dt must be positive");

  // Parameter layout: common blocks first, then the model's own.
  // The descriptions are the contract with the runtime (runtime/nmpc), read
  // from the module's header and its block table.
  std::vector<ParameterBlock> blocks{
      {"x0", std::vector<double>(nx, 0.0), "the measured state x(0)"},
      {"u_prev", std::vector<double>(nu, 0.0), "the input applied last, u(-1), for the rate rows"},
      {"segment", std::vector<double>(kSegmentParameters, 0.0),
       "the Dubins segment of p(s): start x, y (m), heading (rad), then curvature (1/m) and length (m) of pieces 1, 2, 3"},
      {"obstacles", {}, "per slot: centre x, y (m), radius (m), enabled (1) or not (0); unused: the default"},
      {"half_planes", std::vector<double>(4 * planes, 0.0),
       "per slot: unit normal x, y into the free side, offset (m), enabled (1) or not (0); unused: the default"},
      {"robot_radius", {0.3}, "the radius (m) of the robot's disc, kept clear of obstacles and fences"},
      {"terminal_tolerance", {1e-3, 1e-3}, "the band of x(N) = p(s): position in m, heading in rad"},
      {"terminal_slack_weight", {kTerminalSlackWeight}, "the price of leaving that band, per tolerance"}};
  // Unused slots are disabled, with a centre far away so that no prediction
  // sits on it.
  for (std::size_t j = 0; j < slots; ++j) blocks[3].defaults.insert(blocks[3].defaults.end(), {1e6, 1e6, 0.0, 0.0});
  blocks.insert(blocks.end(), model.parameters.begin(), model.parameters.end());
  std::size_t np = 0;
  for (const auto& b : blocks) np += b.defaults.size();

  const std::size_t stage = nu + nx;
  // Variables: N stages, then s, then one slack per terminal row pair.
  rumex::gen::NlpProblem nlp(model.name, N * stage + 1 + kTerminalSlacks, np);
  ParameterView p;
  std::size_t offset = 0;
  for (const auto& b : blocks) {
    if (b.defaults.empty()) continue;
    nlp.name_parameters(b.name, offset, b.defaults.size(), b.description);
    Vec values;
    for (std::size_t i = 0; i < b.defaults.size(); ++i) {
      nlp.set_parameter_default(offset + i, b.defaults[i]);
      values.push_back(nlp.p()[offset + i]);
    }
    p.add(b.name, values);
    offset += b.defaults.size();
  }

  auto u = [&](std::size_t k) {
    Vec v;
    for (std::size_t i = 0; i < nu; ++i) v.push_back(nlp.x()[k * stage + i]);
    return v;
  };
  auto x = [&](std::size_t k) {  // x(0) is the measured state, a parameter
    if (k == 0) return p("x0");
    Vec v;
    for (std::size_t i = 0; i < nx; ++i) v.push_back(nlp.x()[(k - 1) * stage + nu + i]);
    return v;
  };
  const std::size_t s_index = N * stage;
  const Expr s = nlp.x()[s_index];
  std::array<Expr, kSegmentParameters> segment;
  for (std::size_t i = 0; i < kSegmentParameters; ++i) segment[i] = p("segment")[i];
  const SymbolicPose reference = dubins_reference(s, segment);

  for (std::size_t k = 0; k < N; ++k) {
    for (std::size_t i = 0; i < nu; ++i)
      nlp.set_variable(k * stage + i, model.input_lower[i], model.input_upper[i], 0.0);
    for (std::size_t i = 0; i < nx; ++i)
      nlp.set_variable(k * stage + nu + i, model.state_lower[i], model.state_upper[i], 0.0);
  }
  nlp.set_variable(s_index, 0.0, 1.0, 0.0);
  const std::size_t slack_index = s_index + 1;
  for (std::size_t i = 0; i < kTerminalSlacks; ++i) nlp.set_variable(slack_index + i, 0.0, kInfinity, 0.0);
  nlp.name_variables("u0", 0, nu, "the input applied now; u(k) follows at stage_size strides");
  nlp.name_variables("x1", nu, nx, "the state predicted one sample ahead; x(k) follows at stage_size strides");
  nlp.name_variables("s", s_index, 1, "the artificial reference's place on the segment, 0 to 1");
  nlp.name_variables("terminal_slack", slack_index, kTerminalSlacks,
                     "how far x(N) leaves its band in x, y, heading, in tolerances");

  Expr cost = model.offset_cost(s, p);
  std::size_t stage_rows = 0;  // rows of one stage: shooting, model rows, obstacles, half-planes
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t rows_before = nlp.constraints().size();
    const Vec xk = x(k), uk = u(k), x_next = x(k + 1);
    cost += model.stage_cost(xk, uk, reference, p);
    // Shooting: x(k+1) = F(x(k), u(k)) with rk4_substeps RK4 steps.
    Vec next = xk;
    for (int sub = 0; sub < settings.rk4_substeps; ++sub)
      next = rk4_step(model.dynamics, next, uk, settings.dt_s / settings.rk4_substeps);
    for (std::size_t i = 0; i < nx; ++i) nlp.add_constraint(x_next[i] - next[i], 0.0, 0.0, RUMEX_ROW_DYNAMICS);
    for (const Row& r : model.stage_constraints(xk, uk, k == 0 ? p("u_prev") : u(k - 1), p))
      nlp.add_constraint(r.value, r.lower, r.upper, r.kind);
    if (model.state_constraints)
      for (const Row& r : model.state_constraints(x_next, p)) nlp.add_constraint(r.value, r.lower, r.upper, r.kind);
    // Obstacles, on the predicted positions x(1..N), as clearance in metres:
    // |pos - c| - (r + r_robot) >= 0. The squared form has the same feasible
    // set, but its values and gradients grow with the distance, which hurts
    // Ipopt's scaling. A disabled slot is the constant row 1 >= 0: strictly
    // feasible, so its slack never meets its bound.
    const Vec& obstacles = p("obstacles");
    for (std::size_t j = 0; j < slots; ++j) {
      const Expr cx = obstacles[4 * j], cy = obstacles[4 * j + 1], r = obstacles[4 * j + 2], on = obstacles[4 * j + 3];
      const Expr distance = sqrt(square(x_next[0] - cx) + square(x_next[1] - cy));
      nlp.add_constraint(on * (distance - (r + p("robot_radius")[0])) + (1.0 - on), 0.0, kInfinity, RUMEX_ROW_OBSTACLE_CLEARANCE);
    }
    // Half-planes, on x(1..N), in metres: n . pos - offset - r_robot >= 0
    // with n a unit normal into the free side. Each slot is [n_x, n_y,
    // offset, enabled]; a disabled (all-zero) slot is the constant row 1 >= 0.
    // Linear rows: the runtime linearises the fence and polygon obstacles
    // around the robot each step, which keeps the OCP's structure fixed.
    const Vec& half_planes = p("half_planes");
    for (std::size_t j = 0; j < planes; ++j) {
      const Expr normal_x = half_planes[4 * j], normal_y = half_planes[4 * j + 1], offset = half_planes[4 * j + 2],
                 on = half_planes[4 * j + 3];
      const Expr clearance = normal_x * x_next[0] + normal_y * x_next[1] - offset - p("robot_radius")[0];
      nlp.add_constraint(on * clearance + (1.0 - on), 0.0, kInfinity, RUMEX_ROW_FENCE);
    }
    stage_rows = nlp.constraints().size() - rows_before;
  }
  const std::size_t terminal_start = nlp.constraints().size();
  // The predicted pose ends on the artificial reference, to within a
  // tolerance (default 1 mm and 1 mrad): the paper's equality, in effect,
  // but with an interior. With the exact equality the last metres of a short
  // curved segment can leave a single feasible curve (the turning limit active
  // at every stage), where LICQ fails and Ipopt ran out of iterations
  // (measured: 19 of 11 000 solves on the bundled meadow). Rows are scaled
  // by the tolerance, so their bounds are constants: [-1, 1].
  //
  // Softened by an exact penalty: each pose component may miss its band by a
  // slack sigma >= 0 (in tolerances), at a cost of terminal_slack_weight per
  // tolerance. Where the band is reachable the slacks stay zero (an exact
  // penalty: the weight exceeds the band's multipliers; a closed-loop test
  // checks every noise-free prediction ends inside the band), so the
  // solution is the hard-constrained one. Where it is not (millimetres of
  // measurement noise in the last centimetres before a weed: a robot that
  // only drives forward and turns no tighter than r_min cannot take out the
  // offset there), the solve still succeeds, with the pose as close as the
  // limits allow, instead of failing.
  const Vec x_end = x(N);
  const Vec& tolerance = p("terminal_tolerance");
  const std::array<Expr, kTerminalSlacks> miss{(x_end[0] - reference.x) / tolerance[0],
                                               (x_end[1] - reference.y) / tolerance[0],
                                               (x_end[2] - reference.heading) / tolerance[1]};
  for (std::size_t i = 0; i < kTerminalSlacks; ++i) {
    const Expr slack = nlp.x()[slack_index + i];
    nlp.add_constraint(miss[i] + slack, -1.0, kInfinity, RUMEX_ROW_TERMINAL_BAND);
    nlp.add_constraint(miss[i] - slack, -kInfinity, 1.0, RUMEX_ROW_TERMINAL_BAND);
    cost += p("terminal_slack_weight")[0] * slack;
  }
  for (const Row& r : model.terminal_constraints(x_end, u(N - 1), p))
    nlp.add_constraint(r.value, r.lower, r.upper, r.kind);
  nlp.set_objective(cost);

  nlp.define_constant("horizon", static_cast<double>(N));
  nlp.define_constant("dt_s", settings.dt_s);
  nlp.define_constant("nx", static_cast<double>(nx));
  nlp.define_constant("nu", static_cast<double>(nu));
  nlp.define_constant("stage_size", static_cast<double>(stage));
  nlp.define_constant("obstacle_slots", static_cast<double>(slots));
  nlp.define_constant("half_plane_slots", static_cast<double>(planes));
  nlp.define_constant("stage_rows", static_cast<double>(stage_rows));
  nlp.define_constant("terminal_rows", static_cast<double>(nlp.constraints().size() - terminal_start));
  nlp.define_constant("terminal_slacks", static_cast<double>(kTerminalSlacks));
  nlp.define_constant("segment_size", static_cast<double>(kSegmentParameters));
  nlp.define_constant("obstacle_slot_size", 4.0);
  nlp.define_constant("half_plane_slot_size", 4.0);
  nlp.define_constant("pose_x_state", 0.0);
  nlp.define_constant("pose_y_state", 1.0);
  nlp.define_constant("pose_heading_state", 2.0);
  if (model.speed_input) nlp.define_constant("speed_input", static_cast<double>(*model.speed_input));
  if (model.speed_state) {
    nlp.define_constant("speed_state", static_cast<double>(*model.speed_state));
    nlp.define_constant("acceleration_input", static_cast<double>(*model.acceleration_input));
  }

  const rumex::gen::SymbolVector state("state", nx), input("input", nu);
  nlp.set_ode({state, input, model.dynamics(state.elements(), input.elements()), model.state_names, model.state_units,
               model.input_names, model.input_units});
  return nlp;
}

}  // namespace rumex::models
