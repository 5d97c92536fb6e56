#include "rumex/nmpc/ocp_layout.hpp"

#include <cmath>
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

int constant_or(const rumex_nlp& nlp, const std::string& name, int missing) {
  for (int i = 0; i < nlp.n_constants; ++i)
    if (name == nlp.constants[i].name) return static_cast<int>(std::lround(nlp.constants[i].value));
  return missing;
}

int constant(const rumex_nlp& nlp, const std::string& name) {
  const int value = constant_or(nlp, name, -1);
  if (value < 0) throw std::invalid_argument(std::string("module ") + nlp.name + " has no constant " + name);
  return value;
}

// The first slot's defaults: what the runtime writes into a slot it leaves unused.
std::vector<double> unused_slot(const rumex_nlp& nlp, const BlockRef& block) {
  if (!block.present()) return {};
  return std::vector<double>(nlp.p_default + block.offset, nlp.p_default + block.offset + 4);
}

// The runtime reads poses as states 0, 1, 2 (estimator, simulator, follower).
void require_pose_first(const rumex_nlp& nlp) {
  const char* names[] = {"pose_x_state", "pose_y_state", "pose_heading_state"};
  for (int i = 0; i < 3; ++i)
    if (constant_or(nlp, names[i], -1) != i)
      throw std::invalid_argument(std::string("module ") + nlp.name + ": constant " + names[i] + " must be " +
                                  std::to_string(i) + " (this runtime reads the pose as states x, y, heading first)");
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
  for (int i = 0; i < nlp.n_constants; ++i) {
    if (std::string("dt_s") == nlp.constants[i].name) l.dt_s = nlp.constants[i].value;
    // Optional: a module without half-planes keeps only its circles.
    if (std::string("half_plane_slots") == nlp.constants[i].name)
      l.half_plane_slots = static_cast<int>(nlp.constants[i].value);
  }
  if (!(l.dt_s > 0.0)) throw std::invalid_argument(std::string("module ") + nlp.name + " has no positive dt_s");
  if (nlp.ode == nullptr || nlp.ode_nx != l.nx || nlp.ode_nu != l.nu)
    throw std::invalid_argument(std::string("module ") + nlp.name + " has no ode matching its states and inputs");
  l.terminal_slacks = constant(nlp, "terminal_slacks");
  require_pose_first(nlp);
  l.speed_input = constant_or(nlp, "speed_input", -1);
  l.speed_state = constant_or(nlp, "speed_state", -1);
  l.acceleration_input = constant_or(nlp, "acceleration_input", -1);
  if (l.speed_input >= l.nu || l.speed_state >= l.nx || l.acceleration_input >= l.nu ||
      (l.speed_state >= 0) != (l.acceleration_input >= 0))
    throw std::invalid_argument(std::string("module ") + nlp.name +
                                ": speed_input, speed_state or acceleration_input names no input or state");
  if (l.horizon * l.stage_rows + l.terminal_rows != nlp.m || l.horizon * l.stage_size + 1 + l.terminal_slacks != nlp.n)
    throw std::invalid_argument(std::string("module ") + nlp.name + ": sizes disagree with its stage layout");

  l.u0 = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "u0", l.nu);
  l.x1 = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "x1", l.nx);
  l.s = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "s", 1);
  l.terminal_slack = require(nlp, nlp.x_blocks, nlp.n_x_blocks, "x", "terminal_slack", l.terminal_slacks);
  l.x0 = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "x0", l.nx);
  l.u_prev = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "u_prev", l.nu);
  l.segment = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "segment", 9);
  l.robot_radius = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "robot_radius", 1);
  l.terminal_tolerance = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "terminal_tolerance", 2);
  l.terminal_slack_weight = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "terminal_slack_weight", 1);
  if (l.obstacle_slots > 0)
    l.obstacles = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "obstacles", 4 * l.obstacle_slots);
  if (l.half_plane_slots > 0)
    l.half_planes = require(nlp, nlp.p_blocks, nlp.n_p_blocks, "p", "half_planes", 4 * l.half_plane_slots);
  l.unused_obstacle = unused_slot(nlp, l.obstacles);
  l.unused_half_plane = unused_slot(nlp, l.half_planes);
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
