// The extended Kalman filter: RK4 of the model's ODE as the transition, its
// Jacobian by central differences (a handful of states: cheap and exact
// enough), the first components of the state as the measurement.
#include "rumex/estimation/state_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rumex::estimation {
namespace {

constexpr int kHeading = 2;  // x, y, heading lead every model's state

// The chi-square quantile of 1 - 1e-4 with `dof` degrees of freedom, by the
// Wilson-Hilferty cube approximation (within 5 % of the exact value from 2
// degrees of freedom on; the exact 15.14 for 1, where it is poorest).
double chi2_gate(int dof) {
  if (dof == 1) return 15.14;
  const double z = 3.719;  // standard normal quantile of 1 - 1e-4
  const double a = 2.0 / (9.0 * dof);
  const double c = 1.0 - a + z * std::sqrt(a);
  return dof * c * c * c;
}

}  // namespace

StateEstimator::StateEstimator(const rumex_nlp& model, double dt_s, const EstimatorSettings& settings)
    : model_(model),
      dt_s_(dt_s),
      settings_(settings),
      nx_(model.ode_nx),
      nz_(settings.measured_states == 0 ? model.ode_nx : settings.measured_states),
      gate_chi2_(settings.gate_chi2 > 0.0 ? settings.gate_chi2 : chi2_gate(nz_)) {
  if (!model.ode) throw std::invalid_argument(std::string("estimator: model ") + model.name + " has no ODE");
  if (!(dt_s > 0.0)) throw std::invalid_argument("estimator: the sample time must be positive");
  if (nz_ < 1 || nz_ > nx_)
    throw std::invalid_argument("estimator: measured_states must be between 0 (all) and " + std::to_string(nx_));
  if (settings.kind == EstimatorKind::kKalman &&
      !(settings.measurement_std > 0.0 && std::isfinite(settings.measurement_std)))
    throw std::invalid_argument("estimator: a Kalman filter needs a positive, finite measurement_std");
  if (!(settings.process_std >= 0.0) || !(settings.process_floor_std >= 0.0) || !(settings.slip_reference_m > 0.0))
    throw std::invalid_argument("estimator: process noise must be >= 0 and the slip reference > 0");
  work_.resize(static_cast<std::size_t>(std::max(model.work_size, 1)));
  state_ = Eigen::VectorXd::Zero(nx_);
  covariance_ = Eigen::MatrixXd::Identity(nx_, nx_);
}

void StateEstimator::reset(std::span<const double> state) {
  if (static_cast<int>(state.size()) != nx_) throw std::invalid_argument("estimator: reset state has the wrong size");
  state_ = Eigen::Map<const Eigen::VectorXd>(state.data(), nx_);
  covariance_ = Eigen::MatrixXd::Identity(nx_, nx_) * (settings_.process_floor_std * settings_.process_floor_std);
  covariance_.topLeftCorner(nz_, nz_).diagonal().setConstant(settings_.measurement_std * settings_.measurement_std);
  rejections_in_a_row_ = 0;
  seconds_since_measurement_ = 0.0;
}

// One RK4 step of dt_s: the discretisation the controller predicts with.
Eigen::VectorXd StateEstimator::step(const Eigen::VectorXd& x, std::span<const double> input) const {
  auto f = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd rate(nx_);
    model_.ode(at.data(), input.data(), rate.data(), work_.data());
    return rate;
  };
  const double h = dt_s_;
  const Eigen::VectorXd k1 = f(x);
  const Eigen::VectorXd k2 = f(x + h / 2 * k1);
  const Eigen::VectorXd k3 = f(x + h / 2 * k2);
  const Eigen::VectorXd k4 = f(x + h * k3);
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

void StateEstimator::predict(std::span<const double> input) {
  if (static_cast<int>(input.size()) != model_.ode_nu)
    throw std::invalid_argument("estimator: input has the wrong size");
  seconds_since_measurement_ += dt_s_;
  const Eigen::VectorXd next = step(state_, input);
  if (settings_.kind == EstimatorKind::kKalman) {
    Eigen::MatrixXd jacobian(nx_, nx_);  // d next / d state, central differences
    for (int j = 0; j < nx_; ++j) {
      const double h = 1e-6 * std::max(1.0, std::fabs(state_[j]));
      Eigen::VectorXd up = state_, down = state_;
      up[j] += h;
      down[j] -= h;
      jacobian.col(j) = (step(up, input) - step(down, input)) / (2 * h);
    }
    // Slip grows with the distance driven in this sample (sim::PlantSettings).
    const double driven_m = std::hypot(next[0] - state_[0], next[1] - state_[1]);
    const double variance = settings_.process_std * settings_.process_std * driven_m / settings_.slip_reference_m +
                            settings_.process_floor_std * settings_.process_floor_std;
    covariance_ = jacobian * covariance_ * jacobian.transpose();
    covariance_.diagonal().array() += variance;
  }
  state_ = next;
}

double StateEstimator::position_std_m() const {
  if (settings_.kind == EstimatorKind::kPassThrough || nz_ < 2) return settings_.measurement_std;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(covariance_.topLeftCorner<2, 2>(),
                                                                  Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(position.eigenvalues()[1], 0.0));
}

void StateEstimator::restart_on(const Eigen::VectorXd& measurement) {
  state_.head(nz_) = measurement;
  covariance_.topRows(nz_).setZero();
  covariance_.leftCols(nz_).setZero();
  covariance_.topLeftCorner(nz_, nz_).diagonal().setConstant(settings_.measurement_std * settings_.measurement_std);
  rejections_in_a_row_ = 0;
  seconds_since_measurement_ = 0.0;
}

MeasurementUse StateEstimator::correct(std::span<const double> measurement) {
  if (static_cast<int>(measurement.size()) != nz_)
    throw std::invalid_argument("estimator: measurement has the wrong size");
  if (!std::all_of(measurement.begin(), measurement.end(), [](double v) { return std::isfinite(v); }))
    return MeasurementUse::kMissing;
  const Eigen::Map<const Eigen::VectorXd> z(measurement.data(), nz_);
  Eigen::VectorXd innovation = z - state_.head(nz_);
  // The filter keeps the heading continuous (the controller's segments pick
  // the branch nearest it); only the innovation is taken modulo 2 pi.
  if (nz_ > kHeading) innovation[kHeading] = std::remainder(innovation[kHeading], 2 * std::numbers::pi);

  if (settings_.kind == EstimatorKind::kPassThrough) {
    state_.head(nz_) += innovation;
    seconds_since_measurement_ = 0.0;
    return MeasurementUse::kFused;
  }

  const double r = settings_.measurement_std * settings_.measurement_std;
  const Eigen::MatrixXd s = covariance_.topLeftCorner(nz_, nz_) + r * Eigen::MatrixXd::Identity(nz_, nz_);
  const Eigen::LDLT<Eigen::MatrixXd> s_factor(s);
  const double distance2 = innovation.dot(s_factor.solve(innovation));
  if (!(distance2 <= gate_chi2_)) {
    if (++rejections_in_a_row_ < settings_.reset_after_rejections) return MeasurementUse::kRejected;
    Eigen::VectorXd at = state_.head(nz_) + innovation;
    restart_on(at);
    return MeasurementUse::kReset;
  }
  rejections_in_a_row_ = 0;
  seconds_since_measurement_ = 0.0;
  // K = P H' S^-1, with H selecting the first nz_ components.
  const Eigen::MatrixXd gain = s_factor.solve(covariance_.topRows(nz_)).transpose();  // [nx x nz]
  state_ += gain * innovation;
  // Joseph form: stays symmetric and positive semi-definite under rounding.
  Eigen::MatrixXd i_kh = Eigen::MatrixXd::Identity(nx_, nx_);
  i_kh.leftCols(nz_) -= gain;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + r * gain * gain.transpose();
  return MeasurementUse::kFused;
}

}  // namespace rumex::estimation
