// The run's constraint check asks the module: its own rows of the first
// stage, on what was applied, with the tuning in effect. It knows no model.
#include <catch2/catch.hpp>

#include <vector>

#include "rumex/mission/metrics.hpp"
#include "unicycle_accel_nlp.h"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

// A run of samples, each the true state and the input applied from it.
sim::SimulationResult run_of(const std::vector<std::vector<double>>& states,
                             const std::vector<std::vector<double>>& inputs) {
  sim::SimulationResult run;
  for (std::size_t k = 0; k < states.size(); ++k) {
    sim::LogRow row;
    row.t_s = 0.1 * static_cast<double>(k);
    row.state = states[k];
    row.input = inputs[k];
    run.log.push_back(row);
  }
  return run;
}

}  // namespace

TEST_CASE("the unicycle's run is checked against its turning radius, input rate and box, from its own rows",
          "[mission][metrics]") {
  const mission::InputLimits limits = mission::input_limits(unicycle_nlp, {});
  const std::vector<std::vector<double>> states(4, {0.0, 0.0, 0.0});
  SECTION("speeding up within the rate limit (0.05 m/s a sample), turning no tighter than 0.5 m: clean") {
    CHECK(mission::constraint_violations(run_of(states, {{0.05, 0.1}, {0.1, 0.2}, {0.15, 0.3}, {0.2, 0.19}}), limits) ==
          0);
  }
  SECTION("a turn of 0.2 m at 0.2 m/s: one sample under r_min") {
    CHECK(mission::constraint_violations(run_of(states, {{0.05, 0.1}, {0.1, 0.2}, {0.15, 0.3}, {0.2, 0.49}}), limits) ==
          1);
  }
  SECTION("a jump from rest to 0.1 m/s: the rate row") {
    CHECK(mission::constraint_violations(run_of(states, {{0.1, 0.0}, {0.1, 0.0}, {0.1, 0.0}, {0.1, 0.0}}), limits) == 1);
  }
  SECTION("above the top speed of 0.5 m/s: the box") {
    std::vector<std::vector<double>> inputs;
    for (double v = 0.05; v < 0.56; v += 0.05) inputs.push_back({v, 0.0});
    const std::vector<std::vector<double>> many(inputs.size(), {0.0, 0.0, 0.0});
    CHECK(mission::constraint_violations(run_of(many, inputs), limits) == 1);
  }
  SECTION("the tuning in effect decides: an r_min of 0.1 m allows the 0.2 m turn") {
    nmpc::Tuning tighter;
    tighter.r_min_m = 0.1;
    CHECK(mission::constraint_violations(run_of(states, {{0.05, 0.1}, {0.1, 0.2}, {0.15, 0.3}, {0.2, 0.49}}),
                                         mission::input_limits(unicycle_nlp, tighter)) == 0);
  }
}

TEST_CASE("the acceleration model's run is checked on its velocity states, by the same rows", "[mission][metrics]") {
  // States x, y, heading, v, omega; inputs the accelerations. Its turning
  // rows are on the states; there is no rate row on its inputs.
  const mission::InputLimits limits = mission::input_limits(unicycle_accel_nlp, {});
  const std::vector<std::vector<double>> inputs(3, {0.5, 0.0});
  CHECK(mission::constraint_violations(run_of({{0, 0, 0, 0.0, 0.0}, {0, 0, 0, 0.05, 0.1}, {0, 0, 0, 0.1, 0.2}}, inputs),
                                       limits) == 0);
  // omega 0.4 at v 0.1 from the second sample on: each sample is judged by
  // the state its input leads to under the model (v + 0.05, the same
  // omega), a turn of 0.15 / 0.4 = 0.375 m, tighter than r_min.
  CHECK(mission::constraint_violations(run_of({{0, 0, 0, 0.0, 0.0}, {0, 0, 0, 0.1, 0.4}, {0, 0, 0, 0.1, 0.4}}, inputs),
                                       limits) == 2);
}

TEST_CASE("a log that does not fit the model is refused, an empty one has nothing to break", "[mission][metrics]") {
  const mission::InputLimits limits = mission::input_limits(unicycle_nlp, {});
  CHECK(mission::constraint_violations(sim::SimulationResult{}, limits) == 0);
  CHECK_THROWS_WITH(mission::constraint_violations(run_of({{0.0, 0.0, 0.0, 0.0}}, {{0.0, 0.0}}), limits),
                    Catch::Contains("does not fit model unicycle"));
}

TEST_CASE("the module says what its rows are, and names its states and inputs", "[mission][metrics]") {
  REQUIRE(unicycle_nlp.g_kinds != nullptr);
  CHECK(std::string(unicycle_nlp.g_kinds[0]) == "dynamics");
  CHECK(std::string(unicycle_nlp.g_kinds[3]) == "turning radius");
  CHECK(std::string(unicycle_nlp.g_kinds[5]) == "input rate");
  CHECK(std::string(unicycle_nlp.g_kinds[7]) == "obstacle clearance");
  CHECK(std::string(unicycle_nlp.g_kinds[11]) == "fence");
  CHECK(std::string(unicycle_nlp.g_kinds[unicycle_nlp.m - 1]) == "stop within a sample");
  REQUIRE(unicycle_accel_nlp.input_names != nullptr);
  CHECK(std::string(unicycle_accel_nlp.input_names[0]) == "a");
  CHECK(std::string(unicycle_accel_nlp.state_units[3]) == "m/s");
}

TEST_CASE("a percentile is one of the samples: the (floor(q n) + 1)-th smallest, the largest at q = 1", "[mission][metrics]") {
  const std::vector<double> ms{4.0, 1.0, 3.0, 2.0};  // unsorted, as solve times arrive
  CHECK(mission::percentile(ms, 0.0) == 1.0);
  CHECK(mission::percentile(ms, 0.5) == 3.0);  // of an even count, the upper middle
  CHECK(mission::percentile(ms, 0.74) == 3.0);
  CHECK(mission::percentile(ms, 0.75) == 4.0);
  CHECK(mission::percentile(ms, 1.0) == 4.0);
  CHECK(mission::percentile({}, 0.5) == 0.0);
}
