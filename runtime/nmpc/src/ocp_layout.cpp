#include "rumex/nmpc/ocp_layout.hpp"

#include "rumex/nmpc/segment_parameters.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace rumex::nmpc {
namespace {

BlockRef find(const rumex_nlp_block* blocks, int count, const std::string& name) {
  for (int i = 0; i < count; ++i)
    if (name == blocks[i].name) return {blocks[i].offset, blocks[i].size};
  return {};
}

BlockRef require(const rumex_nlp& nlp, const rumex_nlp_block* blocks, int count, const char* vector,
                 const std::string& name, int expected_size) {
  const BlockRef b = find(blocks, count, name);
  if (!b.present())
    throw std::invalid_argument(std::string("module ") + nlp.name + " has no block " + vector + "." + name +
                                ": is it an optimal-control model from models/ocp?");
  if (expected_size > 0 && b.size != expected_size)
    throw std::invalid_argument(std::string("module ") + nlp.name + ": block " + vector + "." + name + " has " +
                                std::to_string(b.size) + " elements, expected " + std::to_string(expected_size));
  return b;
}

std::string module_name(const rumex_nlp& nlp) { return std::string("module ") + nlp.name; }

std::optional<double> find_constant(const rumex_nlp& nlp, const std::string& name) {
  for (int i = 0; i < nlp.n_constants; ++i)
    if (name == nlp.constants[i].name) return nlp.constants[i].value;
  return std::nullopt;
}

// A count or an index: a whole number >= 0, or nothing when the module has none.
std::optional<int> whole_constant(const rumex_nlp& nlp, const std::string& name) {
  const std::optional<double> value = find_constant(nlp, name);
  if (!value) return std::nullopt;
  if (!(*value >= 0.0 && *value <= 1e6 && *value == std::floor(*value)))
    throw std::invalid_argument(module_name(nlp) + ": constant " + name + " is " + std::to_string(*value) +
                                ", not a whole number >= 0");
  return static_cast<int>(*value);
}

int constant(const rumex_nlp& nlp, const std::string& name) {
  const std::optional<int> value = whole_constant(nlp, name);
  if (!value) throw std::invalid_argument(module_name(nlp) + " has no constant " + name);
  return *value;
}

// What the runtime writes into a slot it leaves unused: the module's default
// for every slot, which must be the same for all and disabled (its last
// value, the enabled flag, 0).
std::vector<double> unused_slot(const rumex_nlp& nlp, const BlockRef& block, int slots, const char* name) {
  if (!block.present()) return {};
  const int width = block.size / slots;
  const double* defaults = nlp.p_default + block.offset;
  for (int j = 0; j < slots; ++j)
    for (int i = 0; i < width; ++i)
      if (defaults[j * width + i] != defaults[i] || defaults[width - 1] != 0.0)
        throw std::invalid_argument(module_name(nlp) + ": the defaults of p." + name +
                                    " are not one disabled slot repeated (enabled flag 0)");
  return std::vector<double>(defaults, defaults + width);
}

// The runtime reads poses as states 0, 1, 2 (estimator, simulator, follower).
void require_pose_first(const rumex_nlp& nlp) {
  const char* names[] = {"pose_x_state", "pose_y_state", "pose_heading_state"};
  for (int i = 0; i < 3; ++i)
    if (whole_constant(nlp, names[i]) != i)
      throw std::invalid_argument(module_name(nlp) + ": constant " + names[i] + " must be " + std::to_string(i) +
                                  " (this runtime reads the pose as states x, y, heading first)");
}

// The runtime writes these layouts itself (segment_parameters, set_obstacles,
// set_half_planes): a module must say it expects the same.
void require_size(const rumex_nlp& nlp, const std::string& name, int expected) {
  const std::optional<int> value = whole_constant(nlp, name);
  if (value != expected)
    throw std::invalid_argument(module_name(nlp) + ": constant " + name + " is " +
                                (value ? std::to_string(*value) : std::string("missing")) + ", this runtime writes " +
                                std::to_string(expected));
}

// The forward speed: one input, or one state with the input that accelerates it.
void read_speed(const rumex_nlp& nlp, OcpLayout& l) {
  const std::optional<int> input = whole_constant(nlp, "speed_input"), state = whole_constant(nlp, "speed_state"),
                           acceleration = whole_constant(nlp, "acceleration_input");
  const auto refuse = [&](const std::string& why) { throw std::invalid_argument(module_name(nlp) + ": " + why); };
  if (input && state) refuse("names both speed_input and speed_state; the speed is one or the other");
  if (input && *input >= l.nu) refuse("speed_input " + std::to_string(*input) + " is no input (it has " + std::to_string(l.nu) + ")");
  if (state && *state >= l.nx) refuse("speed_state " + std::to_string(*state) + " is no state (it has " + std::to_string(l.nx) + ")");
  if (state.has_value() != acceleration.has_value()) refuse("speed_state and acceleration_input come together");
  if (acceleration && *acceleration >= l.nu)
    refuse("acceleration_input " + std::to_string(*acceleration) + " is no input (it has " + std::to_string(l.nu) + ")");
  l.speed_input = input.value_or(-1);
  l.speed_state = state.value_or(-1);
  l.acceleration_input = acceleration.value_or(-1);
}

}  // namespace

BlockRef find_parameter_block(const rumex_nlp& nlp, const std::string& name) {
  return find(nlp.p_blocks, nlp.n_p_blocks, name);
}

OcpLayout resolve_layout(const rumex_nlp& nlp) {
  OcpLayout l;
  l.horizon = constant(nlp, "horizon");
  l.nx = constant(nlp, "nx");
  l.nu = constant(nlp, "nu");
  l.stage_size = constant(nlp, "stage_size");
  l.stage_rows = constant(nlp, "stage_rows");
  l.terminal_rows = constant(nlp, "terminal_rows");
  l.obstacle_slots = constant(nlp, "obstacle_slots");
  l.dt_s = find_constant(nlp, "dt_s").value_or(0.0);
  // Optional: a module without half-planes keeps only its circles.
  l.half_plane_slots = whole_constant(nlp, "half_plane_slots").value_or(0);
  if (!(l.dt_s > 0.0)) throw std::invalid_argument(std::string("module ") + nlp.name + " has no positive dt_s");
  if (nlp.ode == nullptr || nlp.ode_nx != l.nx || nlp.ode_nu != l.nu)
    throw std::invalid_argument(std::string("module ") + nlp.name + " has no ode matching its states and inputs");
  l.terminal_slacks = constant(nlp, "terminal_slacks");
  require_pose_first(nlp);
  read_speed(nlp, l);
  require_size(nlp, "segment_size", kSegmentSize);
  if (l.obstacle_slots > 0) require_size(nlp, "obstacle_slot_size", kSlotSize);
  if (l.half_plane_slots > 0) require_size(nlp, "half_plane_slot_size", kSlotSize);
  if (l.horizon * l.stage_rows + l.terminal_rows != nlp.m || l.horizon * l.stage_size + 1 + l.terminal_slacks != nlp.n)
    throw std::invalid_argument(std::string("module ") + nlp.name + ": sizes disagree with its stage layout");

  l.u0 = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "u0", l.nu);
  l.x1 = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "x1", l.nx);
  l.s = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "s", 1);
  l.terminal_slack = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "terminal_slack", l.terminal_slacks);
  l.x0 = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "x0", l.nx);
  l.u_prev = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "u_prev", l.nu);
  l.segment = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "segment", kSegmentSize);
  l.robot_radius = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "robot_radius", 1);
  l.terminal_tolerance = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "terminal_tolerance", 2);
  l.terminal_slack_weight = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "terminal_slack_weight", 1);
  if (l.obstacle_slots > 0)
    l.obstacles = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "obstacles", kSlotSize * l.obstacle_slots);
  if (l.half_plane_slots > 0)
    l.half_planes = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "half_planes", kSlotSize * l.half_plane_slots);
  l.unused_obstacle = unused_slot(nlp, l.obstacles, l.obstacle_slots, "obstacles");
  l.unused_half_plane = unused_slot(nlp, l.half_planes, l.half_plane_slots, "half_planes");
  l.Q = find_parameter_block(nlp, "Q");
  l.R = find_parameter_block(nlp, "R");
  l.q_s = find_parameter_block(nlp, "q_s");
  l.r_min = find_parameter_block(nlp, "r_min");
  l.du_max = find_parameter_block(nlp, "du_max");
  l.quadratic_weight = find_parameter_block(nlp, "quadratic_weight");
  l.distance_weight = find_parameter_block(nlp, "distance_weight");
  l.distance_smoothing = find_parameter_block(nlp, "distance_smoothing");
  l.progress_weight = find_parameter_block(nlp, "progress_weight");
  return l;
}

}  // namespace rumex::nmpc
