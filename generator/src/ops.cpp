// The operation table (see ops.hpp): value, partials, simplification and C
// spelling of every operation, side by side.
#include "rumex/gen/ops.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace rumex::gen {
namespace detail {
double sinc_derivative_value(int order, double x);  // special_functions.cpp
}  // namespace detail

namespace {

const Expr kNoRule{static_cast<const Node*>(nullptr)};

Expr no_partial(Expr, int) { return Expr(0.0); }

// Simplification rules. Each sees the (not all constant) operands.
Expr simplify_add(std::span<const Expr> a, double) {
  if (a[0].is_constant(0.0)) return a[1];
  if (a[1].is_constant(0.0)) return a[0];
  if (a[1].op() == OpCode::kNeg) return a[0] - a[1].arg(0);
  if (a[0].op() == OpCode::kNeg) return a[1] - a[0].arg(0);
  return kNoRule;
}

Expr simplify_sub(std::span<const Expr> a, double) {
  if (a[0] == a[1]) return Expr(0.0);
  if (a[1].is_constant(0.0)) return a[0];
  if (a[0].is_constant(0.0)) return -a[1];
  if (a[1].op() == OpCode::kNeg) return a[0] + a[1].arg(0);
  return kNoRule;
}

Expr simplify_mul(std::span<const Expr> a, double) {
  for (int i = 0; i < 2; ++i) {
    const Expr k = a[i];
    const Expr other = a[1 - i];
    if (k.is_constant(0.0)) return Expr(0.0);  // x*0 = 0: the generator assumes finite values
    if (k.is_constant(1.0)) return other;
    if (k.is_constant(-1.0)) return -other;
  }
  return kNoRule;
}

Expr simplify_div(std::span<const Expr> a, double) {
  if (a[1].is_constant(1.0)) return a[0];
  if (a[1].is_constant(-1.0)) return -a[0];
  if (a[0].is_constant(0.0)) return Expr(0.0);
  return kNoRule;
}

Expr simplify_neg(std::span<const Expr> a, double) {
  if (a[0].op() == OpCode::kNeg) return a[0].arg(0);
  if (a[0].op() == OpCode::kSub) return a[0].arg(1) - a[0].arg(0);
  return kNoRule;
}

Expr simplify_pow_int(std::span<const Expr> a, double n) {
  if (n == 0.0) return Expr(1.0);
  if (n == 1.0) return a[0];
  if (n == 2.0) return square(a[0]);
  return kNoRule;
}

Expr simplify_square(std::span<const Expr> a, double) {
  if (a[0].op() == OpCode::kNeg || a[0].op() == OpCode::kAbs) return square(a[0].arg(0));
  return kNoRule;
}

Expr simplify_abs(std::span<const Expr> a, double) {
  if (a[0].op() == OpCode::kNeg) return abs(a[0].arg(0));
  if (a[0].op() == OpCode::kAbs || a[0].op() == OpCode::kSquare) return a[0];
  return kNoRule;
}

Expr simplify_min_max(std::span<const Expr> a, double) { return a[0] == a[1] ? a[0] : kNoRule; }

Expr simplify_less(std::span<const Expr> a, double) { return a[0] == a[1] ? Expr(0.0) : kNoRule; }

Expr simplify_reflexive(std::span<const Expr> a, double) { return a[0] == a[1] ? Expr(1.0) : kNoRule; }

Expr simplify_select(std::span<const Expr> a, double) {
  if (a[0].is_constant()) return a[0].constant_value() != 0.0 ? a[1] : a[2];
  if (a[1] == a[2]) return a[1];
  return kNoRule;
}

Expr simplify_sinc_derivative(std::span<const Expr>, double order) {
  if (order < 0.0) throw std::invalid_argument("sinc_derivative: negative order");
  return kNoRule;
}

constexpr int kOps = static_cast<int>(OpCode::kCount);

// Order must follow OpCode; checked at start-up by op_info().
const std::array<OpInfo, kOps> kTable = {{
    {"constant", 0, false, nullptr, nullptr, nullptr, ""},
    {"symbol", 0, false, nullptr, nullptr, nullptr, ""},
    {"add", 2, true, [](const double* a, double) { return a[0] + a[1]; },
     [](Expr, int) { return Expr(1.0); }, simplify_add, "{0} + {1}"},
    {"sub", 2, false, [](const double* a, double) { return a[0] - a[1]; },
     [](Expr, int i) { return Expr(i == 0 ? 1.0 : -1.0); }, simplify_sub, "{0} - {1}"},
    {"mul", 2, true, [](const double* a, double) { return a[0] * a[1]; },
     [](Expr n, int i) { return n.arg(1 - i); }, simplify_mul, "{0} * {1}"},
    {"div", 2, false, [](const double* a, double) { return a[0] / a[1]; },
     [](Expr n, int i) { return i == 0 ? 1.0 / n.arg(1) : -n / n.arg(1); }, simplify_div,
     "{0} / {1}"},
    {"neg", 1, false, [](const double* a, double) { return -a[0]; },
     [](Expr, int) { return Expr(-1.0); }, simplify_neg, "-{0}"},
    {"pow_int", 1, false, [](const double* a, double n) { return std::pow(a[0], n); },
     [](Expr n, int) {
       const int k = static_cast<int>(n.node()->param);
       return static_cast<double>(k) * pow(n.arg(0), k - 1);
     },
     simplify_pow_int, "pow({0}, {3})"},
    {"square", 1, false, [](const double* a, double) { return a[0] * a[0]; },
     [](Expr n, int) { return 2.0 * n.arg(0); }, simplify_square, "{0} * {0}"},
    {"sqrt", 1, false, [](const double* a, double) { return std::sqrt(a[0]); },
     [](Expr n, int) { return 0.5 / n; }, nullptr, "sqrt({0})"},
    {"exp", 1, false, [](const double* a, double) { return std::exp(a[0]); },
     [](Expr n, int) { return n; }, nullptr, "exp({0})"},
    {"log", 1, false, [](const double* a, double) { return std::log(a[0]); },
     [](Expr n, int) { return 1.0 / n.arg(0); }, nullptr, "log({0})"},
    {"sin", 1, false, [](const double* a, double) { return std::sin(a[0]); },
     [](Expr n, int) { return cos(n.arg(0)); }, nullptr, "sin({0})"},
    {"cos", 1, false, [](const double* a, double) { return std::cos(a[0]); },
     [](Expr n, int) { return -sin(n.arg(0)); }, nullptr, "cos({0})"},
    {"tan", 1, false, [](const double* a, double) { return std::tan(a[0]); },
     [](Expr n, int) { return 1.0 + square(n); }, nullptr, "tan({0})"},
    {"atan2", 2, false, [](const double* a, double) { return std::atan2(a[0], a[1]); },
     [](Expr n, int i) {
       const Expr y = n.arg(0), x = n.arg(1);
       const Expr r2 = square(x) + square(y);
       return i == 0 ? x / r2 : -y / r2;
     },
     nullptr, "atan2({0}, {1})"},
    {"tanh", 1, false, [](const double* a, double) { return std::tanh(a[0]); },
     [](Expr n, int) { return 1.0 - square(n); }, nullptr, "tanh({0})"},
    {"abs", 1, false, [](const double* a, double) { return std::fabs(a[0]); },
     [](Expr n, int) { return select(n.arg(0) < 0.0, -1.0, 1.0); }, simplify_abs, "fabs({0})"},
    {"min", 2, true, [](const double* a, double) { return std::fmin(a[0], a[1]); },
     [](Expr n, int i) {
       const Expr first_wins = n.arg(0) <= n.arg(1);
       return i == 0 ? first_wins : 1.0 - first_wins;
     },
     simplify_min_max, "fmin({0}, {1})"},
    {"max", 2, true, [](const double* a, double) { return std::fmax(a[0], a[1]); },
     [](Expr n, int i) {
       const Expr first_wins = n.arg(1) <= n.arg(0);
       return i == 0 ? first_wins : 1.0 - first_wins;
     },
     simplify_min_max, "fmax({0}, {1})"},
    {"less", 2, false, [](const double* a, double) { return a[0] < a[1] ? 1.0 : 0.0; }, no_partial,
     simplify_less, "({0} < {1} ? 1.0 : 0.0)"},
    {"less_equal", 2, false, [](const double* a, double) { return a[0] <= a[1] ? 1.0 : 0.0; },
     no_partial, simplify_reflexive, "({0} <= {1} ? 1.0 : 0.0)"},
    {"equal", 2, true, [](const double* a, double) { return a[0] == a[1] ? 1.0 : 0.0; }, no_partial,
     simplify_reflexive, "({0} == {1} ? 1.0 : 0.0)"},
    {"select", 3, false, [](const double* a, double) { return a[0] != 0.0 ? a[1] : a[2]; },
     [](Expr n, int i) {
       if (i == 0) return Expr(0.0);
       return i == 1 ? select(n.arg(0), 1.0, 0.0) : select(n.arg(0), 0.0, 1.0);
     },
     simplify_select, "({0} != 0.0 ? {1} : {2})"},
    {"sinc_derivative", 1, false,
     [](const double* a, double order) { return detail::sinc_derivative_value(static_cast<int>(order), a[0]); },
     [](Expr n, int) { return sinc_derivative(n.arg(0), static_cast<int>(n.node()->param) + 1); },
     simplify_sinc_derivative, "rumex_sinc_derivative({3}, {0})"},
}};

}  // namespace

const OpInfo& op_info(OpCode op) {
  const auto i = static_cast<std::size_t>(op);
  if (i >= kTable.size()) throw std::out_of_range("unknown operation code");
  return kTable[i];
}

bool needs_special_functions(OpCode op) { return op == OpCode::kSincDerivative; }

}  // namespace rumex::gen
