// Classic RK4 over an optimal-control module's own ODE (rumex_nlp::ode): the
// discretisation its shooting rows use, for runtimes that roll the model out
// (the simulated plant, a controller's cold start).
#pragma once

#include <span>
#include <vector>

#include "rumex_nlp.h"

namespace rumex::nlp {

class OdeStepper {
 public:
  // `model` must have an ODE (throws std::invalid_argument naming it if not)
  // and outlive the stepper. Scratch is sized here, once.
  explicit OdeStepper(const rumex_nlp& model);

  // x(t + dt_s) from `state` [ode_nx] under `input` [ode_nu] held constant, in
  // `substeps` RK4 steps (>= 1); writes `next` [ode_nx], which may alias `state`.
  void step(std::span<const double> state, std::span<const double> input, double dt_s, int substeps,
            std::span<double> next);

 private:
  const rumex_nlp& model_;
  std::vector<double> work_, x_, k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace rumex::nlp
