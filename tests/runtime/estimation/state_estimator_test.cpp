// The state estimator on the generated unicycle: a robot driving a circle
// with slip, measured with RTK-like noise, dropouts and jumps.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "rumex/estimation/state_estimator.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;
using estimation::MeasurementUse;

namespace {

constexpr double kDt = UNICYCLE_NLP_DT_S;
const std::vector<double> kInput{0.4, 0.4};  // a circle of radius 1 m

estimation::EstimatorSettings kalman(double measurement_std, double slip_std) {
  estimation::EstimatorSettings s;
  s.kind = estimation::EstimatorKind::kKalman;
  s.measurement_std = measurement_std;
  s.process_std = slip_std;
  return s;
}

// The truth one sample on, slipping as sim::PlantSettings says.
std::vector<double> drive(const std::vector<double>& state, double slip_std, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<double> next = sim::integrate(unicycle_nlp, state, kInput, kDt, 10);
  const double driven = std::hypot(next[0] - state[0], next[1] - state[1]);
  for (double& v : next) v += slip_std * std::sqrt(driven / 0.05) * unit(rng);
  return next;
}

double position_error(std::span<const double> a, const std::vector<double>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

}  // namespace

TEST_CASE("the Kalman filter follows a slipping robot more closely than its noisy fixes", "[estimation]") {
  const double measurement_std = 0.02, slip_std = 0.005;
  estimation::StateEstimator filter(unicycle_nlp, kDt, kalman(measurement_std, slip_std));
  std::vector<double> truth{0.0, 0.0, 0.0};
  filter.reset(truth);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, measurement_std);
  double filtered2 = 0.0, measured2 = 0.0;
  const int samples = 600;
  for (int k = 0; k < samples; ++k) {
    truth = drive(truth, slip_std, rng);
    filter.predict(kInput);
    std::vector<double> z = truth;
    for (double& v : z) v += noise(rng);
    REQUIRE(filter.correct(z) != MeasurementUse::kMissing);
    filtered2 += std::pow(position_error(filter.state(), truth), 2);
    measured2 += std::pow(position_error(z, truth), 2);
  }
  const double filtered_rms = std::sqrt(filtered2 / samples), measured_rms = std::sqrt(measured2 / samples);
  INFO("RMS position error: filtered " << filtered_rms << " m, measured " << measured_rms << " m");
  CHECK(filtered_rms < 0.6 * measured_rms);
}

TEST_CASE("a dropout is bridged by the model, and the time without a fix is told", "[estimation][fault]") {
  estimation::StateEstimator filter(unicycle_nlp, kDt, kalman(0.01, 0.0));
  std::vector<double> truth{0.0, 0.0, 0.0};
  filter.reset(truth);
  std::mt19937_64 rng(1);
  const std::vector<double> nothing(3, NAN);
  for (int k = 0; k < 10; ++k) {
    truth = drive(truth, 0.0, rng);
    filter.predict(kInput);
    CHECK(filter.correct(nothing) == MeasurementUse::kMissing);
  }
  CHECK(filter.seconds_since_measurement() == Approx(1.0));
  for (double v : filter.state()) CHECK(std::isfinite(v));
  // The model is the plant's, so dead reckoning without slip is nearly exact.
  CHECK(position_error(filter.state(), truth) < 1e-6);
  CHECK(filter.correct(truth) == MeasurementUse::kFused);
  CHECK(filter.seconds_since_measurement() == 0.0);
}

TEST_CASE("a fix half a metre off is rejected; a lasting one is believed after a few samples",
          "[estimation][fault]") {
  estimation::StateEstimator filter(unicycle_nlp, kDt, kalman(0.01, 0.005));
  const std::vector<double> at_rest{1.0, 2.0, 0.5};
  filter.reset(at_rest);
  std::vector<double> jumped = at_rest;
  jumped[1] += 0.5;
  const int needed = filter.settings().reset_after_rejections;
  for (int k = 1; k < needed; ++k) {
    filter.predict(std::vector<double>{0.0, 0.0});
    CHECK(filter.correct(jumped) == MeasurementUse::kRejected);
    CHECK(position_error(filter.state(), at_rest) < 1e-9);  // the estimate stays put
  }
  filter.predict(std::vector<double>{0.0, 0.0});
  CHECK(filter.correct(jumped) == MeasurementUse::kReset);
  CHECK(position_error(filter.state(), jumped) < 1e-9);
  filter.predict(std::vector<double>{0.0, 0.0});
  CHECK(filter.correct(jumped) == MeasurementUse::kFused);
}

TEST_CASE("a heading measured across the +-pi seam is a small innovation, not a turn", "[estimation]") {
  estimation::StateEstimator filter(unicycle_nlp, kDt, kalman(0.01, 0.0));
  filter.reset(std::vector<double>{0.0, 0.0, 3.13});
  filter.predict(std::vector<double>{0.0, 0.0});
  CHECK(filter.correct(std::vector<double>{0.0, 0.0, -3.13}) == MeasurementUse::kFused);
  // 2 pi - 6.26 = 0.023 rad apart: the estimate moves toward the seam, not through zero.
  CHECK(filter.state()[2] > 3.13);
}

TEST_CASE("pass-through hands the measurement on, and still dead-reckons a dropout", "[estimation]") {
  estimation::EstimatorSettings through;
  through.kind = estimation::EstimatorKind::kPassThrough;
  estimation::StateEstimator filter(unicycle_nlp, kDt, through);
  filter.reset(std::vector<double>{0.0, 0.0, 0.0});
  filter.predict(kInput);
  CHECK(filter.correct(std::vector<double>{0.3, -0.2, 1.0}) == MeasurementUse::kFused);
  CHECK(filter.state()[0] == 0.3);
  CHECK(filter.state()[2] == 1.0);
  filter.predict(std::vector<double>{0.5, 0.0});
  CHECK(filter.correct(std::vector<double>{NAN, 0.0, 0.0}) == MeasurementUse::kMissing);
  CHECK(filter.state()[0] == Approx(0.3 + 0.05 * std::cos(1.0)));
}

TEST_CASE("an estimator is refused what it cannot work with", "[estimation]") {
  CHECK_THROWS_WITH(estimation::StateEstimator(unicycle_nlp, kDt, kalman(0.0, 0.01)),
                    Catch::Contains("positive, finite measurement_std"));
  estimation::EstimatorSettings too_many = kalman(0.01, 0.0);
  too_many.measured_states = 4;
  CHECK_THROWS_WITH(estimation::StateEstimator(unicycle_nlp, kDt, too_many), Catch::Contains("measured_states"));
  CHECK_THROWS_WITH(estimation::StateEstimator(unicycle_nlp, 0.0, kalman(0.01, 0.0)), Catch::Contains("sample time"));
  estimation::StateEstimator filter(unicycle_nlp, kDt, kalman(0.01, 0.0));
  CHECK_THROWS_WITH(filter.correct(std::vector<double>{0.0, 0.0}), Catch::Contains("wrong size"));
}
