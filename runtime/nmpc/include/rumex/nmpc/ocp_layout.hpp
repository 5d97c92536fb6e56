// Where things live in a generated optimal-control NLP (models/ocp): found by
// name in the descriptor's tables once, at start-up, so that nothing later does
// index arithmetic and a module that lacks a block fails at construction.
#pragma once

#include <string>
#include <vector>

#include "rumex_nlp.h"

namespace rumex::nmpc {

// The values of one obstacle slot (centre x, centre y, radius, enabled) or
// half-plane slot (normal x, normal y, offset, enabled), as the runtime
// writes them; a module's obstacle_slot_size and half_plane_slot_size must
// say the same (checked at load).
inline constexpr int kSlotSize = 4;

// A resolved block of x or p.
struct BlockRef {
  int offset = 0;
  int size = 0;
  bool present() const { return size > 0; }
};

struct OcpLayout {
  int horizon = 0;     // N
  double dt_s = 0.0;   // sampling time
  int nx = 0;          // model states; the first three are the pose x, y, heading (checked)
  int nu = 0;          // model inputs
  int stage_size = 0;  // variables per stage: nu + nx
  int stage_rows = 0;  // constraint rows per stage
  int terminal_rows = 0;
  int terminal_slacks = 0;  // variables after s: the terminal pose's slacks
  int obstacle_slots = 0;
  int half_plane_slots = 0;  // 0 for a module without them
  // What an unused slot holds (the module's defaults), kSlotSize values each.
  std::vector<double> unused_obstacle, unused_half_plane;
  // The forward speed (constants speed_input, or speed_state with
  // acceleration_input); -1: the module names none.
  int speed_input = -1;
  int speed_state = -1;
  int acceleration_input = -1;

  // In x: u(0), x(1) (later stages follow at stage_size strides), s and
  // the terminal band's slacks (in tolerances).
  BlockRef u0, x1, s, terminal_slack;
  // In p: common to every model of models/ocp.
  BlockRef x0, u_prev, segment, obstacles, half_planes, robot_radius;
  BlockRef terminal_tolerance;  // [position m, heading rad] of x(N) = p(s)
  BlockRef terminal_slack_weight;  // price of leaving that band, per tolerance
  // In p: tuning blocks; absent ones have size 0.
  BlockRef Q, R, q_s, r_min, du_max;
  // In p: the cost's shape beside the paper's terms (models/ocp/distance_pull.hpp).
  BlockRef quadratic_weight, distance_weight, distance_smoothing, progress_weight;

  int u(int k) const { return u0.offset + k * stage_size; }        // first element of u(k), k < N
  int x(int k) const { return x1.offset + (k - 1) * stage_size; }  // first element of x(k), 1 <= k <= N
};

// Throws std::invalid_argument naming the module and what it lacks or gets
// wrong (a missing block or constant, a pose that is not states 0-2, a speed
// that names no input or state, slot or segment sizes other than the
// runtime's, unused slots that are not one disabled default).
OcpLayout resolve_layout(const rumex_nlp& nlp);

// A block of p by name, or size 0 if there is none.
BlockRef find_parameter_block(const rumex_nlp& nlp, const std::string& name);

}  // namespace rumex::nmpc
