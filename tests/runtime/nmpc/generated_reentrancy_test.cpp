// Generated C keeps all state in the caller's work array, so two threads may
// evaluate the same module at once and get exactly what one thread gets.
#include <catch2/catch.hpp>

#include <random>
#include <thread>

#include "unicycle_nlp.h"

namespace {

struct Evaluation {
  std::vector<double> x, p, lam, g, jac, hess;
};

Evaluation random_inputs(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const rumex_nlp& d = unicycle_nlp;
  Evaluation e{std::vector<double>(d.n), std::vector<double>(d.p_default, d.p_default + d.np),
               std::vector<double>(d.m), {}, {}, {}};
  for (double& v : e.x) v = uniform(rng);
  for (double& v : e.lam) v = uniform(rng);
  return e;
}

// Evaluates g, the Jacobian and the Hessian `repeats` times with one work array.
void evaluate(Evaluation& e, int repeats) {
  const rumex_nlp& d = unicycle_nlp;
  std::vector<double> work(d.work_size);
  e.g.assign(d.m, 0.0);
  e.jac.assign(d.nnz_jac_g, 0.0);
  e.hess.assign(d.nnz_hess_l, 0.0);
  const double sigma = 1.0;
  for (int r = 0; r < repeats; ++r) {
    d.g(e.x.data(), e.p.data(), e.g.data(), work.data());
    d.jac_g(e.x.data(), e.p.data(), e.jac.data(), work.data());
    d.hess_l(e.x.data(), e.p.data(), &sigma, e.lam.data(), e.hess.data(), work.data());
  }
}

}  // namespace

TEST_CASE("two threads evaluating the generated NMPC at once get the single-threaded results", "[generated][threads]") {
  Evaluation alone_a = random_inputs(1), alone_b = random_inputs(2);
  evaluate(alone_a, 1);
  evaluate(alone_b, 1);

  Evaluation together_a = random_inputs(1), together_b = random_inputs(2);
  std::thread first([&] { evaluate(together_a, 2000); });
  std::thread second([&] { evaluate(together_b, 2000); });
  first.join();
  second.join();

  CHECK(together_a.g == alone_a.g);
  CHECK(together_a.jac == alone_a.jac);
  CHECK(together_a.hess == alone_a.hess);
  CHECK(together_b.g == alone_b.g);
  CHECK(together_b.jac == alone_b.jac);
  CHECK(together_b.hess == alone_b.hess);
  CHECK(alone_a.hess != alone_b.hess);  // the two threads really did different work
}
