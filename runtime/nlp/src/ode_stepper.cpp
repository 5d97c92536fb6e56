#include "rumex/nlp/ode_stepper.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rumex::nlp {

OdeStepper::OdeStepper(const rumex_nlp& model)
    : model_(model),
      work_(static_cast<std::size_t>(std::max(model.work_size, 1))),
      x_(static_cast<std::size_t>(model.ode_nx)),
      k1_(x_.size()),
      k2_(x_.size()),
      k3_(x_.size()),
      k4_(x_.size()),
      tmp_(x_.size()) {
  if (!model.ode) throw std::invalid_argument(std::string("model ") + model.name + " has no ODE");
}

void OdeStepper::step(std::span<const double> state, std::span<const double> input, double dt_s, int substeps,
                      std::span<double> next) {
  if (state.size() != x_.size() || next.size() != x_.size() || input.size() != static_cast<std::size_t>(model_.ode_nu))
    throw std::invalid_argument(std::string("model ") + model_.name + ": state or input of the wrong size");
  if (substeps < 1) throw std::invalid_argument("RK4: at least one substep");
  const std::size_t nx = x_.size();
  std::copy(state.begin(), state.end(), x_.begin());
  const double h = dt_s / substeps;
  auto f = [&](const std::vector<double>& at, std::vector<double>& rate) {
    model_.ode(at.data(), input.data(), rate.data(), work_.data());
  };
  for (int k = 0; k < substeps; ++k) {
    f(x_, k1_);
    for (std::size_t i = 0; i < nx; ++i) tmp_[i] = x_[i] + h / 2 * k1_[i];
    f(tmp_, k2_);
    for (std::size_t i = 0; i < nx; ++i) tmp_[i] = x_[i] + h / 2 * k2_[i];
    f(tmp_, k3_);
    for (std::size_t i = 0; i < nx; ++i) tmp_[i] = x_[i] + h * k3_[i];
    f(tmp_, k4_);
    for (std::size_t i = 0; i < nx; ++i) x_[i] += h / 6 * (k1_[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
  }
  std::copy(x_.begin(), x_.end(), next.begin());
}

}  // namespace rumex::nlp
