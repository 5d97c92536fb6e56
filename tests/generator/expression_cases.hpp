// A battery of test expressions, each written once as a generic function so the
// same text builds symbols (Expr), and evaluates hyper-dual numbers (the oracle).
// Together they use every operation of the table.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hyper_dual.hpp"
#include "rumex/gen/expr.hpp"

namespace rumex::test {

// One step of RK4 for the unicycle x' = v cos(th), y' = v sin(th), th' = w.
// v = [x, y, th, v, w]; returns the next [x, y, th] after dt = 0.1 s.
template <class T>
std::vector<T> unicycle_rk4_step(const std::vector<T>& v) {
  const double dt = 0.1;
  auto f = [&](const std::vector<T>& s) { return std::vector<T>{v[3] * cos(s[2]), v[3] * sin(s[2]), v[4]}; };
  auto shifted = [](const std::vector<T>& s, const std::vector<T>& k, double h) {
    return std::vector<T>{s[0] + h * k[0], s[1] + h * k[1], s[2] + h * k[2]};
  };
  const std::vector<T> s{v[0], v[1], v[2]};
  const auto k1 = f(s);
  const auto k2 = f(shifted(s, k1, dt / 2));
  const auto k3 = f(shifted(s, k2, dt / 2));
  const auto k4 = f(shifted(s, k3, dt));
  std::vector<T> next;
  for (int i = 0; i < 3; ++i) next.push_back(s[i] + dt / 6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
  return next;
}

struct ExpressionCase {
  std::string name;
  std::size_t inputs;
  std::function<std::vector<rumex::gen::Expr>(const std::vector<rumex::gen::Expr>&)> symbolic;
  std::function<std::vector<HyperDual>(const std::vector<HyperDual>&)> oracle;
  // Points where the case is smooth; random points in [-1, 1]^n are added.
  std::vector<std::vector<double>> special_points;
};

#define RUMEX_CASE(name, n, body, ...)                                                      \
  ExpressionCase {                                                                          \
    name, n, [](const std::vector<rumex::gen::Expr>& v) { return std::vector<rumex::gen::Expr> body; }, \
        [](const std::vector<HyperDual>& v) { return std::vector<HyperDual> body; }, __VA_ARGS__ \
  }

inline std::vector<ExpressionCase> expression_cases() {
  return {
      RUMEX_CASE("arithmetic", 3, ({v[0] * v[1] + v[0] / (v[1] + 3.0) - v[2], -(v[0] - v[2]) * v[1]}), {}),
      RUMEX_CASE("integer powers", 2, ({pow(v[0], 3) * v[1] + pow(v[1] + 2.0, -2), square(v[0] - v[1])}), {}),
      RUMEX_CASE("sqrt exp log", 3, ({sqrt(v[1] * v[1] + 1.0) + exp(v[0] * v[1]) * log(v[2] + 3.0)}), {}),
      RUMEX_CASE("trigonometry", 3, ({sin(v[0]) * cos(v[1]) + tan(v[2] / 2.0), atan2(v[1], v[0] + 2.0)}), {}),
      RUMEX_CASE("tanh", 2, ({tanh(v[0] * v[1] - 0.3)}), {}),
      RUMEX_CASE("abs min max", 3, ({abs(v[0] - v[1]) * v[2] + min(v[0], v[1] * v[2]) + max(v[0] * v[0], v[2])}),
                 {}),
      RUMEX_CASE("select and comparisons", 3,
                 ({select(v[0] < v[1], sin(v[0] * v[2]), cos(v[1]) * v[2]),
                   select(v[2] >= v[0], v[0] * v[1], v[1] * v[1] * v[2]) + select(equal(v[0], v[1]), 1.0, v[2])}),
                 {}),
      RUMEX_CASE("sinc", 2, ({sinc(v[0] * v[1]), sinc(v[0] - v[1]) * v[1]}),
                 {{0.0, 0.0}, {0.0, 0.7}, {1e-9, 0.5}, {0.3, 0.3 + 1e-7}, {0.05, -0.9}, {1.0, 1.2}}),
      RUMEX_CASE("unicycle rk4 step", 5, (unicycle_rk4_step(v)), {{0, 0, 0, 0, 0}, {1, 2, 3.1, 0.5, -1.9}}),
  };
}

#undef RUMEX_CASE

}  // namespace rumex::test
