// Weeds per hour: where a closed loop's time went, and the least time the
// same drive could take under the model's limits (issue 17's measure).
#pragma once

#include "rumex/mission/drive.hpp"
#include "rumex/mission/metrics.hpp"

namespace rumex::mission {

struct Throughput {
  double mission_s = 0.0;  // from the first sample to the last weed's end of dwell (or the end of the run)
  double driving_s = 0.0;  // per follower phase
  double stopping_s = 0.0;
  double dwelling_s = 0.0;
  // Samples driving or stopping at a ground speed below slow_speed_mps: the
  // crawl of an approach.
  double slow_s = 0.0;
  double slow_speed_mps = 0.1;
  // The least time for the drive's segments: each stretch from one weed to
  // the next (via points passed at speed) from rest to rest at v_max with
  // the acceleration the rate limits allow, plus the dwell on every weed.
  // Turning limits are left out (the plan's radius keeps v_max feasible on
  // its arcs for the paper's model), so it is a floor, not a schedule.
  // 0 for a module that names no forward speed.
  double floor_s = 0.0;
  double v_max_mps = 0.0;
  double a_max_mps2 = 0.0;
  int weeds_treated = 0;
  double weeds_per_hour() const { return mission_s > 0.0 ? weeds_treated * 3600.0 / mission_s : 0.0; }
  double floor_ratio() const { return floor_s > 0.0 ? mission_s / floor_s : 0.0; }
};

// The model's speed and acceleration limits, from the speed its module
// names: an input with its rate limit per sample as acceleration, or a state
// with its bound and the box of the input that accelerates it. NaN for a
// module that names none. `dt_s` is the controller's sample time.
void speed_limits(const rumex_nlp& model, const InputLimits& limits, double dt_s, double& v_max_mps,
                  double& a_max_mps2);

Throughput measure_throughput(const rumex_nlp& model, const Drive& drive, const InputLimits& limits, double dwell_s);

// Rest to rest over length_m at most v_max with |a| <= a_max (a trapezoid,
// or a triangle when the stretch is too short to reach v_max).
double rest_to_rest_s(double length_m, double v_max_mps, double a_max_mps2);

}  // namespace rumex::mission
