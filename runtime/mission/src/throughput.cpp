#include "rumex/mission/throughput.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rumex/nmpc/ocp_layout.hpp"

namespace rumex::mission {

double rest_to_rest_s(double length_m, double v_max_mps, double a_max_mps2) {
  if (!(v_max_mps > 0.0) || !(a_max_mps2 > 0.0)) throw std::invalid_argument("throughput: limits must be positive");
  if (length_m <= 0.0) return 0.0;
  const double ramps_m = v_max_mps * v_max_mps / a_max_mps2;  // accelerating and braking at full rate
  if (length_m >= ramps_m) return length_m / v_max_mps + v_max_mps / a_max_mps2;
  return 2.0 * std::sqrt(length_m / a_max_mps2);
}

void speed_limits(const rumex_nlp& model, const InputLimits& limits, double dt_s, double& v_max_mps,
                  double& a_max_mps2) {
  const nmpc::OcpLayout layout = nmpc::resolve_layout(model);
  if (layout.speed_state >= 0) {
    v_max_mps = model.x_upper[layout.x1.offset + layout.speed_state];
    a_max_mps2 = limits.upper.at(static_cast<std::size_t>(layout.acceleration_input));
  } else if (layout.speed_input >= 0) {
    v_max_mps = limits.upper.at(static_cast<std::size_t>(layout.speed_input));
    a_max_mps2 = limits.du_max.empty() ? INFINITY : limits.du_max[static_cast<std::size_t>(layout.speed_input)] / dt_s;
  } else {
    v_max_mps = a_max_mps2 = NAN;  // the module names no speed
  }
}

Throughput measure_throughput(const rumex_nlp& model, const Drive& drive, const InputLimits& limits, double dwell_s) {
  Throughput t;
  const sim::SimulationResult& r = drive.result;
  const double dt = nmpc::resolve_layout(model).dt_s;
  speed_limits(model, limits, dt, t.v_max_mps, t.a_max_mps2);

  for (std::size_t i = 0; i < r.log.size(); ++i) {
    const sim::LogRow& row = r.log[i];
    if (row.phase == nmpc::Phase::kDone) break;
    if (row.phase == nmpc::Phase::kDriving) t.driving_s += dt;
    if (row.phase == nmpc::Phase::kStopping) t.stopping_s += dt;
    if (row.phase == nmpc::Phase::kDwelling) t.dwelling_s += dt;
    if (row.phase != nmpc::Phase::kDwelling && i + 1 < r.log.size()) {
      const double speed = std::hypot(r.log[i + 1].state[0] - row.state[0], r.log[i + 1].state[1] - row.state[1]) / dt;
      if (speed < t.slow_speed_mps) t.slow_s += dt;
    }
    t.mission_s = row.t_s + dt;
  }
  for (const auto& v : r.visits) t.weeds_treated += v.missed ? 0 : 1;

  if (std::isnan(t.v_max_mps)) return t;  // no speed named: no floor
  // Rest to rest from weed to weed; via points are passed at speed.
  double stretch_m = 0.0;
  int weeds = 0;
  for (std::size_t k = 0; k < drive.segments.size(); ++k) {
    stretch_m += drive.segments[k].length_m();
    if (drive.weed_of_segment[k] < 0) continue;
    t.floor_s += rest_to_rest_s(stretch_m, t.v_max_mps, t.a_max_mps2);
    stretch_m = 0.0;
    ++weeds;
  }
  t.floor_s += rest_to_rest_s(stretch_m, t.v_max_mps, t.a_max_mps2) + weeds * dwell_s;
  return t;
}

}  // namespace rumex::mission
