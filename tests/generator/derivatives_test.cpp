// Exact derivatives: every case of the battery is differentiated symbolically and
// compared with hyper-dual numbers (exact), central differences, and a few
// hand-derived closed forms; patterns are checked to hold every nonzero.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "expression_cases.hpp"
#include "rumex/gen/derivatives.hpp"
#include "rumex/gen/function.hpp"

using namespace rumex::gen;
using rumex::test::HyperDual;

namespace {

double scale(double reference) { return std::max(1.0, std::fabs(reference)); }

std::vector<std::vector<double>> test_points(const rumex::test::ExpressionCase& c) {
  std::vector<std::vector<double>> points = c.special_points;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    std::vector<double> p(c.inputs);
    for (double& x : p) x = uniform(rng);
    points.push_back(p);
  }
  return points;
}

// d outputs / d v_i (seed b) and d^2 outputs / d v_i d v_j (seeds b, c).
std::vector<HyperDual> oracle(const rumex::test::ExpressionCase& c, const std::vector<double>& point, std::size_t i,
                              std::size_t j) {
  std::vector<HyperDual> v;
  for (std::size_t k = 0; k < point.size(); ++k) v.emplace_back(point[k], k == i ? 1.0 : 0.0, k == j ? 1.0 : 0.0, 0.0);
  return c.oracle(v);
}

double central_difference(const rumex::test::ExpressionCase& c, std::vector<double> point, std::size_t out,
                          std::size_t i) {
  const double h = 1e-6 * std::max(1.0, std::fabs(point[i]));
  auto value = [&](double xi) {
    std::vector<HyperDual> v(point.begin(), point.end());
    v[i] = xi;
    return c.oracle(v)[out].a;
  };
  return (value(point[i] + h) - value(point[i] - h)) / (2 * h);
}

}  // namespace

TEST_CASE("gradients, Jacobians and Hessians of every operation are exact", "[derivatives]") {
  for (const auto& c : rumex::test::expression_cases()) {
    SECTION(c.name) {
      const SymbolVector v("v", c.inputs);
      const std::vector<Expr> outputs = c.symbolic(v.elements());
      const SparseMatrix jac = jacobian(outputs, v.elements());

      std::vector<FunctionOutput> function_outputs{FunctionOutput::dense("y", outputs),
                                                   FunctionOutput::sparse("jac", jac)};
      std::vector<SparseMatrix> hessians;
      for (std::size_t k = 0; k < outputs.size(); ++k) {
        hessians.push_back(hessian_lower(outputs[k], v.elements()));
        function_outputs.push_back(FunctionOutput::sparse("hess" + std::to_string(k), hessians.back()));
        // The full Hessian, both triangles, to check symmetry.
        const std::vector<Expr> grad = gradient(outputs[k], v.elements());
        std::vector<Expr> full;
        for (Expr g : grad)
          for (Expr h : gradient(g, v.elements())) full.push_back(h);
        function_outputs.push_back(FunctionOutput::dense("full" + std::to_string(k), full));
      }
      const Function f("battery", {v}, function_outputs);
      const std::size_t n = c.inputs;

      for (const auto& point : test_points(c)) {
        INFO("case " << c.name << " at v = (" << point[0] << ", " << point[1] << ", ...)");
        const auto values = f.evaluate({point});

        // Jacobian: every entry in the pattern matches, every entry outside is exactly zero.
        std::vector<std::vector<double>> dense_jac(outputs.size(), std::vector<double>(n, 0.0));
        for (std::size_t e = 0; e < jac.entries.size(); ++e) dense_jac[jac.entries[e].row][jac.entries[e].col] = values[1][e];
        for (std::size_t i = 0; i < n; ++i) {
          const auto exact = oracle(c, point, i, i);
          for (std::size_t k = 0; k < outputs.size(); ++k) {
            INFO("d y" << k << " / d v" << i);
            CHECK(values[0][k] == Approx(exact[k].a).epsilon(1e-14).margin(1e-14));
            CHECK(std::fabs(dense_jac[k][i] - exact[k].b) <= 1e-12 * scale(exact[k].b));
            CHECK(std::fabs(dense_jac[k][i] - central_difference(c, point, k, i)) <= 1e-6 * scale(exact[k].b));
          }
        }
        for (std::size_t k = 0; k < outputs.size(); ++k) {
          std::vector<std::vector<double>> lower(n, std::vector<double>(n, 0.0));
          const SparseMatrix& h = hessians[k];
          for (std::size_t e = 0; e < h.entries.size(); ++e) {
            REQUIRE(h.entries[e].row >= h.entries[e].col);
            lower[h.entries[e].row][h.entries[e].col] = values[2 + 2 * k][e];
          }
          const auto& full = values[3 + 2 * k];
          for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j <= i; ++j) {
              INFO("d2 y" << k << " / d v" << i << " d v" << j);
              const double exact = oracle(c, point, i, j)[k].d;
              CHECK(std::fabs(lower[i][j] - exact) <= 1e-12 * scale(exact));
              CHECK(std::fabs(full[i * n + j] - full[j * n + i]) <= 1e-12 * scale(exact));
              // Outside the pattern the oracle is exactly zero, not merely small.
              bool in_pattern = false;
              for (const auto& e : h.entries) in_pattern = in_pattern || (e.row == i && e.col == j);
              if (!in_pattern) CHECK(exact == 0.0);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("derivatives agree with hand-derived closed forms", "[derivatives]") {
  const SymbolVector v("v", 2);
  const Expr x = v[0], y = v[1];
  const double a = 0.7, b = -1.3;
  auto value = [&](Expr e) { return Function("closed_form", {v}, {FunctionOutput::dense("y", {e})}).evaluate({{a, b}})[0][0]; };
  auto d = [&](Expr e, Expr wrt) { return gradient(e, std::vector{wrt})[0]; };

  // d/dx sin(x) y = cos(x) y;  d2/dx2 = -sin(x) y;  d2/dxdy = cos(x)
  const Expr f = sin(x) * y;
  CHECK(std::fabs(value(d(f, x)) - std::cos(a) * b) <= 1e-12);
  CHECK(std::fabs(value(d(d(f, x), x)) + std::sin(a) * b) <= 1e-12);
  CHECK(std::fabs(value(d(d(f, x), y)) - std::cos(a)) <= 1e-12);
  // atan2(y, x): d/dy = x / (x^2 + y^2), d/dx = -y / (x^2 + y^2)
  const Expr g = atan2(y, x);
  CHECK(std::fabs(value(d(g, y)) - a / (a * a + b * b)) <= 1e-12);
  CHECK(std::fabs(value(d(g, x)) + b / (a * a + b * b)) <= 1e-12);
  // x^5: 5 x^4 and 20 x^3
  CHECK(std::fabs(value(d(pow(x, 5), x)) - 5 * std::pow(a, 4)) <= 1e-12);
  CHECK(std::fabs(value(d(d(pow(x, 5), x), x)) - 20 * std::pow(a, 3)) <= 1e-12);
  // tanh: 1 - tanh^2
  CHECK(std::fabs(value(d(tanh(x), x)) - (1 - std::tanh(a) * std::tanh(a))) <= 1e-12);
}

TEST_CASE("sinc is exact at and near zero, with its derivatives", "[derivatives][sinc]") {
  const SymbolVector v("v", 1);
  const Expr s = sinc(v[0]);
  const Expr s1 = gradient(s, v.elements())[0];
  const Expr s2 = gradient(s1, v.elements())[0];
  const Expr s3 = gradient(s2, v.elements())[0];
  const Function f("sinc_derivatives", {v}, {FunctionOutput::dense("y", {s, s1, s2, s3})});

  // Exact values at 0: 1, 0, -1/3, 0.
  const auto at0 = f.evaluate({{0.0}})[0];
  CHECK(at0[0] == 1.0);
  CHECK(at0[1] == 0.0);
  CHECK(std::fabs(at0[2] + 1.0 / 3.0) <= 1e-15);
  CHECK(at0[3] == 0.0);
  // Near 0 the series: sinc' ~ -x/3, sinc'' ~ -1/3 + x^2/10, sinc''' ~ x/5.
  const double x = 1e-7;
  const auto near0 = f.evaluate({{x}})[0];
  CHECK(std::fabs(near0[1] + x / 3) <= 1e-12 * x);
  CHECK(std::fabs(near0[2] + 1.0 / 3.0) <= 1e-13);
  CHECK(std::fabs(near0[3] - x / 5) <= 1e-12 * x);
  // Both branches of the evaluation meet continuously at |x| = 1.
  const auto below = f.evaluate({{std::nextafter(1.0, 0.0)}})[0];
  const auto above = f.evaluate({{1.0}})[0];
  for (int k = 0; k < 4; ++k) CHECK(std::fabs(below[k] - above[k]) <= 1e-14);
  // Far from 0 the closed form sin(x)/x.
  CHECK(std::fabs(f.evaluate({{2.5}})[0][0] - std::sin(2.5) / 2.5) <= 1e-15);
}

TEST_CASE("zero derivatives never enter a pattern", "[derivatives][sparsity]") {
  const SymbolVector x("x", 3);
  const SymbolVector p("p", 1);
  // x2 enters only linearly, x1 not at all; p is a parameter, not a variable.
  const Expr f = p[0] * square(x[0]) + 3.0 * x[2] + (x[1] - x[1]);
  const SparseMatrix h = hessian_lower(f, x.elements());
  REQUIRE(h.entries.size() == 1);
  CHECK(h.entries[0].row == 0);
  CHECK(h.entries[0].col == 0);
  const SparseMatrix j = jacobian(std::vector{f}, x.elements());
  REQUIRE(j.entries.size() == 2);
  CHECK(j.entries[0].col == 0);
  CHECK(j.entries[1].col == 2);
}
