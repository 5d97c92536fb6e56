// The user-facing spelling of operations: operators and <cmath>-like functions,
// each a one-line forward to make_expr, plus a readable rendering.
#include <fmt/format.h>

#include <stdexcept>

#include "rumex/gen/expr.hpp"
#include "rumex/gen/ops.hpp"

namespace rumex::gen {

Expr operator+(Expr a, Expr b) { return make_expr(OpCode::kAdd, {a, b}); }
Expr operator-(Expr a, Expr b) { return make_expr(OpCode::kSub, {a, b}); }
Expr operator*(Expr a, Expr b) { return make_expr(OpCode::kMul, {a, b}); }
Expr operator/(Expr a, Expr b) { return make_expr(OpCode::kDiv, {a, b}); }
Expr operator-(Expr a) { return make_expr(OpCode::kNeg, {a}); }
Expr& operator+=(Expr& a, Expr b) { return a = a + b; }
Expr& operator-=(Expr& a, Expr b) { return a = a - b; }
Expr& operator*=(Expr& a, Expr b) { return a = a * b; }

Expr pow(Expr base, int exponent) {
  return make_expr(OpCode::kPowInt, {base}, static_cast<double>(exponent));
}
Expr square(Expr x) { return make_expr(OpCode::kSquare, {x}); }
Expr sqrt(Expr x) { return make_expr(OpCode::kSqrt, {x}); }
Expr exp(Expr x) { return make_expr(OpCode::kExp, {x}); }
Expr log(Expr x) { return make_expr(OpCode::kLog, {x}); }
Expr sin(Expr x) { return make_expr(OpCode::kSin, {x}); }
Expr cos(Expr x) { return make_expr(OpCode::kCos, {x}); }
Expr tan(Expr x) { return make_expr(OpCode::kTan, {x}); }
Expr atan2(Expr y, Expr x) { return make_expr(OpCode::kAtan2, {y, x}); }
Expr tanh(Expr x) { return make_expr(OpCode::kTanh, {x}); }
Expr abs(Expr x) { return make_expr(OpCode::kAbs, {x}); }
Expr fabs(Expr x) { return abs(x); }
Expr min(Expr a, Expr b) { return make_expr(OpCode::kMin, {a, b}); }
Expr max(Expr a, Expr b) { return make_expr(OpCode::kMax, {a, b}); }
Expr sinc(Expr x) { return sinc_derivative(x, 0); }
Expr sinc_derivative(Expr x, int order) {
  if (order < 0) throw std::invalid_argument("sinc_derivative: order must be >= 0");
  return make_expr(OpCode::kSincDerivative, {x}, static_cast<double>(order));
}

Expr operator<(Expr a, Expr b) { return make_expr(OpCode::kLess, {a, b}); }
Expr operator<=(Expr a, Expr b) { return make_expr(OpCode::kLessEqual, {a, b}); }
Expr operator>(Expr a, Expr b) { return b < a; }
Expr operator>=(Expr a, Expr b) { return b <= a; }
Expr equal(Expr a, Expr b) { return make_expr(OpCode::kEqual, {a, b}); }
Expr select(Expr condition, Expr if_true, Expr if_false) {
  return make_expr(OpCode::kSelect, {condition, if_true, if_false});
}

std::string to_string(Expr e) {
  if (e.is_constant()) return fmt::format("{}", e.constant_value());
  if (e.is_symbol()) return fmt::format("{}[{}]", symbol_group_name(e), symbol_element(e));
  const OpInfo& info = op_info(e.op());
  std::array<std::string, 3> args;
  for (std::size_t i = 0; i < e.arity(); ++i) {
    const Expr a = e.arg(i);
    args[i] = (a.is_constant() || a.is_symbol()) ? to_string(a) : fmt::format("({})", to_string(a));
  }
  return fmt::format(fmt::runtime(info.c_format), args[0], args[1], args[2],
                     static_cast<int>(e.node()->param));
}

}  // namespace rumex::gen
