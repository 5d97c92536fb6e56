#include "loop_report.hpp"

#include <fmt/format.h>

namespace rumex::cli {

using nlohmann::ordered_json;

ordered_json trouble_json(const sim::TroubleCounts& c) {
  return {{"measurements_missing", c.measurements_missing},
          {"measurements_rejected", c.measurements_rejected},
          {"estimator_resets", c.estimator_resets},
          {"safe_stop_samples", c.safe_stop_samples},
          {"solves_failed", c.solves_failed},
          {"solves_cut_by_budget", c.solves_cut},
          {"retries", c.retries},
          {"rejoins", c.rejoins},
          {"detours", c.detours}};
}

std::string recovered_line(const sim::TroubleCounts& c) {
  if (c.retries + c.rejoins + c.measurements_missing + c.measurements_rejected + c.safe_stop_samples + c.solves_cut == 0)
    return {};
  return fmt::format("recovered       {} retries and {} rejoins ({} round an obstacle), {} measurements missing, {} "
                     "rejected, {} estimator resets, {} samples braking blind, {} solves cut by the budget\n",
                     c.retries, c.rejoins, c.detours, c.measurements_missing, c.measurements_rejected,
                     c.estimator_resets, c.safe_stop_samples, c.solves_cut);
}

ordered_json time_json(const mission::Throughput& t, bool with_floor) {
  ordered_json json{{"mission_s", t.mission_s},
                    {"driving_s", t.driving_s},
                    {"stopping_s", t.stopping_s},
                    {"dwelling_s", t.dwelling_s},
                    {"below_0_1_mps_s", t.slow_s}};
  if (with_floor) {
    json["floor_s"] = t.floor_s;
    json["over_floor"] = t.floor_ratio();
  }
  json["weeds_per_hour"] = t.weeds_per_hour();
  if (with_floor) {
    json["floor_v_max_mps"] = t.v_max_mps;
    json["floor_a_max_mps2"] = t.a_max_mps2;
  }
  return json;
}

std::string time_line(const mission::Throughput& t, bool with_floor) {
  std::string line = fmt::format("time            {:.1f} s: driving {:.1f}, stopping {:.1f}, dwelling {:.1f}; {:.1f} s "
                                 "below {:g} m/s; ",
                                 t.mission_s, t.driving_s, t.stopping_s, t.dwelling_s, t.slow_s, t.slow_speed_mps);
  if (with_floor) line += fmt::format("floor {:.1f} s ({:.2f} x); ", t.floor_s, t.floor_ratio());
  return line + fmt::format("{:.0f} weeds per hour\n", t.weeds_per_hour());
}

}  // namespace rumex::cli
