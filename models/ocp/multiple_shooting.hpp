// The generic transcription of an NMPC with an artificial reference (Lorenzen
// et al., as used by Ghorab & Lorenzen): direct multiple shooting with RK4,
// variables ordered stage by stage [u(0), x(1), u(1), ..., u(N-1), x(N), s,
// three terminal slacks], terminal pose(x(N)) = p(s) on a Dubins segment
// (within a tolerance, softened by an exact penalty), circle obstacles, and
// half-planes the runtime sets each step (a fence's nearby edges, the sides
// of polygon obstacles facing the robot).
// A model supplies only its dynamics, costs and constraints.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ocp/dubins_reference.hpp"
#include "rumex/gen/nlp.hpp"
#include "rumex_nlp.h"  // the row kinds (RUMEX_ROW_...), shared with the runtime

namespace rumex::models {

using Vec = std::vector<rumex::gen::Expr>;

// The terminal pose rows (x, y, heading) each have a slack, priced at the
// parameter terminal_slack_weight (default below) per tolerance of miss.
inline constexpr std::size_t kTerminalSlacks = 3;
inline constexpr double kTerminalSlackWeight = 1e2;

// Parameters by block name, e.g. p("Q")[0].
class ParameterView {
 public:
  const Vec& operator()(const std::string& block) const;
  void add(const std::string& block, Vec values) { blocks_[block] = std::move(values); }

 private:
  std::map<std::string, Vec> blocks_;
};

struct ParameterBlock {
  std::string name;
  std::vector<double> defaults;  // its size is the block's size
  std::string description = {};  // its elements in order, for the module's header
};

// One constraint row: lower <= value <= upper, and what it is in words
// ("turning radius", "input rate", ...): the module's g_kinds, by which the
// runtime checks an applied input against the model's own limits.
struct Row {
  rumex::gen::Expr value;
  double lower;
  double upper;
  std::string kind;
};

struct ShootingSettings {
  std::size_t horizon = 20;      // N, paper value
  double dt_s = 0.1;             // sampling time, paper value
  int rk4_substeps = 1;          // RK4 steps per interval
  std::size_t obstacle_slots = 4;
  std::size_t half_plane_slots = 4;
};

struct ShootingModel {
  std::string name;
  std::size_t nx = 0;  // the first three states are the pose (x, y, heading)
  std::size_t nu = 0;
  std::vector<double> input_lower, input_upper;  // [nu]
  std::vector<double> state_lower, state_upper;  // [nx], also on x(N)
  // For logs and figures, one per state and input: "v", "m/s".
  std::vector<std::string> state_names, state_units, input_names, input_units;
  std::vector<ParameterBlock> parameters;        // the model's own
  // The forward speed, for the runtime's least-time estimate (weeds per
  // hour): an input, whose rate limit (du_max) is the acceleration; or a
  // state, driven by acceleration_input, whose box is the acceleration.
  // Neither: the module has no speed to report, and no estimate is made.
  std::optional<std::size_t> speed_input;
  std::optional<std::size_t> speed_state, acceleration_input;
  std::function<Vec(const Vec& x, const Vec& u)> dynamics;  // dx/dt
  // l(x(k), u(k)) given the reference pose p(s); k = 0..N-1.
  std::function<rumex::gen::Expr(const Vec& x, const Vec& u, const SymbolicPose& reference, const ParameterView& p)>
      stage_cost;
  std::function<rumex::gen::Expr(rumex::gen::Expr s, const ParameterView& p)> offset_cost;
  // Rows on u(k) and u(k-1) (u(-1) is the parameter u_prev) for k = 0..N-1.
  std::function<std::vector<Row>(const Vec& x, const Vec& u, const Vec& u_before, const ParameterView& p)>
      stage_constraints;
  // Rows on each predicted state x(1..N), e.g. limits on velocity states.
  // Optional: leave empty when the model has none.
  std::function<std::vector<Row>(const Vec& x, const ParameterView& p)> state_constraints;
  // Rows on x(N) and u(N-1), e.g. what lets the robot stop at p(s).
  std::function<std::vector<Row>(const Vec& x_end, const Vec& u_last, const ParameterView& p)> terminal_constraints;
};

// The NLP, with blocks x0, u_prev, segment, obstacles, half_planes,
// robot_radius, terminal_tolerance, terminal_slack_weight and the model's
// parameters named in p (each described, the unused obstacle and half-plane
// slots as their defaults); u0, x1, s, terminal_slack named in x; the
// constants horizon, dt_s, nx, nu, stage_size, obstacle_slots,
// half_plane_slots, stage_rows, terminal_rows, terminal_slacks,
// pose_x_state, pose_y_state, pose_heading_state and the model's speed
// (speed_input, or speed_state and acceleration_input); and the model's ode. Constraint rows come stage by stage (shooting, model rows,
// state rows on x(k+1), obstacles, half-planes), then the terminal rows (two per pose
// component, then the model's).
rumex::gen::NlpProblem transcribe(const ShootingModel& model, const ShootingSettings& settings);

// One RK4 step of dx/dt = f(x, u) over dt.
Vec rk4_step(const std::function<Vec(const Vec&, const Vec&)>& f, const Vec& x, const Vec& u, double dt);

}  // namespace rumex::models
