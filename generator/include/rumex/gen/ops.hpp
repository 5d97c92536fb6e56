// The one operation table: every symbolic operation is defined here once, with
// its value, its partial derivatives, its simplification rules and its C
// spelling. The interpreter, the differentiator, the simplifier and the C
// printer all read this table; nothing else switches over operations.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "rumex/gen/expr.hpp"

namespace rumex::gen {

enum class OpCode : std::uint8_t {
  kConstant,
  kSymbol,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kNeg,
  kPowInt,
  kSquare,
  kSqrt,
  kExp,
  kLog,
  kSin,
  kCos,
  kTan,
  kAtan2,
  kTanh,
  kAbs,
  kMin,
  kMax,
  kLess,
  kLessEqual,
  kEqual,
  kSelect,
  kSincDerivative,
  kCount  // number of operations, not an operation
};

struct OpInfo {
  std::string_view name;
  int arity;  // 0 for leaves (constants, symbols)
  bool commutative;
  // Numeric value from the argument values; `param` as in Node::param.
  double (*eval)(const double* args, double param);
  // Symbolic partial derivative of `node` with respect to its argument `arg`.
  // May refer to `node` itself (d exp(x) = exp(x)). Null for leaves.
  Expr (*partial)(Expr node, int arg);
  // An equivalent simpler expression, or a null-node Expr when no rule applies.
  // Called after constant folding, before hash-consing. May be null.
  Expr (*simplify)(std::span<const Expr> args, double param);
  // C99 spelling with fmt placeholders: {0} {1} {2} are the operands, {3} the
  // integer param. Operands arrive already parenthesised where needed.
  std::string_view c_format;
};

const OpInfo& op_info(OpCode op);

// True when the C spelling of the operation needs the special-function helpers
// (templates/special_functions.c) to be emitted alongside.
bool needs_special_functions(OpCode op);

}  // namespace rumex::gen
