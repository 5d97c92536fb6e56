// What the controller believes the robot's state is: an extended Kalman
// filter over the generated model's own ODE, fed with the applied input and
// a noisy pose (RTK-GPS and a heading source), or a plain pass-through of
// the measurement. Both dead-reckon through the model when a measurement is
// missing or not finite, so a dropout never reaches the controller as NaN.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Dense>

#include "rumex_nlp.h"

namespace rumex::estimation {

enum class EstimatorKind {
  kPassThrough,  // the measured components are taken as they come
  kKalman,       // extended Kalman filter with an outlier gate
};

struct EstimatorSettings {
  EstimatorKind kind = EstimatorKind::kKalman;
  // Measured components: the first `measured_states` of the model's state
  // (3: x, y, heading, which every model of models/ocp starts with; a model
  // with velocity states adds what wheel odometry gives). 0: all of them.
  int measured_states = 0;
  double measurement_std = 0.01;  // per measured component, m or rad (> 0 for kKalman)
  // Slip: the state's random walk per `slip_reference_m` driven (the plant's
  // model of wheel slip, sim::PlantSettings): a robot that stands does not slip.
  double process_std = 0.005;
  double slip_reference_m = 0.05;
  // A floor under the process noise, so that the filter never trusts its
  // model absolutely (a standing robot can still be pushed).
  double process_floor_std = 1e-4;
  // Outlier gate: a measurement whose squared Mahalanobis distance to the
  // prediction exceeds this is rejected. 0: the chi-square quantile of
  // 1 - 1e-4 for the number of measured components (21.1 for a pose), so a
  // true measurement is rejected about once in 10 000 samples.
  double gate_chi2 = 0.0;
  // After this many rejected measurements in a row the filter believes them
  // (the robot really is elsewhere, e.g. it slid): it restarts on the
  // measurement instead of ignoring the world for ever.
  int reset_after_rejections = 5;
};

// What correct() did with a measurement.
enum class MeasurementUse { kFused, kMissing, kRejected, kReset };

class StateEstimator {
 public:
  // `model` must be an optimal-control module (it has an ODE) and outlive the
  // estimator; `dt_s` is the sample time. Throws std::invalid_argument for
  // a module without an ODE, measured_states outside 1..nx, or a Kalman
  // filter with a measurement_std that is not positive.
  StateEstimator(const rumex_nlp& model, double dt_s, const EstimatorSettings& settings = {});

  // Starts from a known state [nx] (e.g. the robot's pose at switch-on).
  void reset(std::span<const double> state);

  // One sample ahead under `input` [nu], applied for dt_s.
  void predict(std::span<const double> input);

  // Fuses a measurement [measured_states]; any non-finite component makes
  // it missing. Heading innovations are taken modulo 2 pi.
  MeasurementUse correct(std::span<const double> measurement);

  std::span<const double> state() const { return {state_.data(), static_cast<std::size_t>(state_.size())}; }
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  // The standard deviation (m) of the position along its least certain
  // direction; for pass-through, the measurement's own (settings).
  double position_std_m() const;
  // Time since the last fused (or reset-on) measurement.
  double seconds_since_measurement() const { return seconds_since_measurement_; }
  const EstimatorSettings& settings() const { return settings_; }
  int measured_states() const { return nz_; }

 private:
  Eigen::VectorXd step(const Eigen::VectorXd& x, std::span<const double> input) const;
  void restart_on(const Eigen::VectorXd& measurement);

  const rumex_nlp& model_;
  double dt_s_;
  EstimatorSettings settings_;
  int nx_;
  int nz_;
  double gate_chi2_;
  Eigen::VectorXd state_;
  Eigen::MatrixXd covariance_;
  mutable std::vector<double> work_;
  int rejections_in_a_row_ = 0;
  double seconds_since_measurement_ = 0.0;
};

}  // namespace rumex::estimation
