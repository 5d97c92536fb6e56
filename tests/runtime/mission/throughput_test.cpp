// Weeds per hour: the time floor of a drive and where a run's time went.
#include <catch2/catch.hpp>


#include "rumex/mission/throughput.hpp"
#include "../../support/edited_module.hpp"
#include "bicycle_nlp.h"
#include "unicycle_accel_nlp.h"
#include "unicycle_nlp.h"

using namespace rumex;

TEST_CASE("rest to rest: a trapezoid when v_max is reached, a triangle when the stretch is too short") {
  // 0.5 m/s, 0.5 m/s^2: 0.5 m of ramps, 1 s of them.
  CHECK(mission::rest_to_rest_s(10.0, 0.5, 0.5) == Approx(20.0 + 1.0));
  CHECK(mission::rest_to_rest_s(0.5, 0.5, 0.5) == Approx(2.0));
  CHECK(mission::rest_to_rest_s(0.125, 0.5, 0.5) == Approx(1.0));  // 2 sqrt(L / a)
  CHECK(mission::rest_to_rest_s(0.0, 0.5, 0.5) == 0.0);
  CHECK_THROWS_AS(mission::rest_to_rest_s(1.0, 0.0, 0.5), std::invalid_argument);
}

TEST_CASE("the floor passes via points at speed and stops on every weed for its dwell") {
  mission::Drive drive;
  const dubins::Path straight_4m = dubins::shortest_path({0, 0, 0}, {4, 0, 0}, 0.55);
  drive.segments = {straight_4m, straight_4m, straight_4m};
  drive.weed_of_segment = {-1, 7, 3};  // a via point, then two weeds
  const mission::InputLimits limits = mission::input_limits(unicycle_nlp, {});
  const mission::Throughput t = mission::measure_throughput(unicycle_nlp, drive, limits, 1.0);
  CHECK(t.v_max_mps == Approx(0.5));
  CHECK(t.a_max_mps2 == Approx(0.5));  // 0.05 m/s per 0.1 s sample
  // 8 m rest to rest (17 s), 4 m rest to rest (9 s), two dwells.
  CHECK(t.floor_s == Approx(17.0 + 9.0 + 2.0));
}

TEST_CASE("a run's time by phase, its crawl, and weeds per hour") {
  mission::Drive drive;
  drive.segments = {dubins::shortest_path({0, 0, 0}, {1, 0, 0}, 0.55)};
  drive.weed_of_segment = {0};
  // Ten samples driving at 0.5 m/s, five crawling at 0.05, five dwelling, done.
  double x = 0.0, t = 0.0;
  auto sample = [&](nmpc::Phase phase, double speed) {
    sim::LogRow row;
    row.t_s = t;
    row.state = {x, 0.0, 0.0};
    row.phase = phase;
    drive.result.log.push_back(row);
    x += speed * 0.1, t += 0.1;
  };
  for (int i = 0; i < 10; ++i) sample(nmpc::Phase::kDriving, 0.5);
  for (int i = 0; i < 5; ++i) sample(nmpc::Phase::kStopping, 0.05);
  for (int i = 0; i < 5; ++i) sample(nmpc::Phase::kDwelling, 0.0);
  sample(nmpc::Phase::kDone, 0.0);
  drive.result.visits.push_back({});
  const mission::Throughput tp =
      mission::measure_throughput(unicycle_nlp, drive, mission::input_limits(unicycle_nlp, {}), 0.5);
  CHECK(tp.driving_s == Approx(1.0));
  CHECK(tp.stopping_s == Approx(0.5));
  CHECK(tp.dwelling_s == Approx(0.5));
  CHECK(tp.slow_s == Approx(0.5));
  CHECK(tp.mission_s == Approx(2.0));
  CHECK(tp.weeds_per_hour() == Approx(1800.0));
}

TEST_CASE("the floor follows the speed the module names: an input's rate, or a state's bound and its input's box") {
  mission::Drive drive;
  drive.segments = {dubins::shortest_path({0, 0, 0}, {4, 0, 0}, 0.55)};
  drive.weed_of_segment = {0};
  const mission::Throughput states = mission::measure_throughput(
      unicycle_accel_nlp, drive, mission::input_limits(unicycle_accel_nlp, {}), 1.0);
  CHECK(states.v_max_mps == Approx(0.5));   // the bound of state v
  CHECK(states.a_max_mps2 == Approx(0.5));  // the box of input a
  const mission::Throughput bicycle =
      mission::measure_throughput(bicycle_nlp, drive, mission::input_limits(bicycle_nlp, {}), 1.0);
  CHECK(bicycle.v_max_mps == Approx(0.5));
  CHECK(bicycle.a_max_mps2 == Approx(0.5));  // 0.05 m/s per 0.1 s sample
  CHECK(bicycle.floor_s == Approx(9.0 + 1.0));

  // A module that names no speed: no floor, rather than a guess.
  test::EditedModule silent(unicycle_nlp);
  silent.remove("speed_input");
  const mission::Throughput none =
      mission::measure_throughput(silent.nlp(), drive, mission::input_limits(silent.nlp(), {}), 1.0);
  CHECK(none.floor_s == 0.0);
  CHECK(none.floor_ratio() == 0.0);
}
