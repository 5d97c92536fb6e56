// Symbolic scalar expressions: immutable, hash-consed nodes of a DAG.
//
// Building the same sub-expression twice yields the same node, so common
// sub-expressions are shared by construction and never need a separate CSE pass.
// Simplification (constant folding, x+0, x*1, x*0, x-x, -(-x), x/1, canonical
// operand order of commutative operations) happens at construction, driven by
// the operation table in ops.hpp.
//
// Nodes live in one process-wide pool for the life of the process (the
// generator is a short-lived command). The pool is not thread-safe: build
// expressions from one thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rumex::gen {

enum class OpCode : std::uint8_t;

// One node of the expression DAG. Never constructed directly: use Expr.
struct Node {
  OpCode op;
  std::uint8_t arity;
  // Constant: its value. PowInt: the integer exponent. SincDerivative: the
  // derivative order. Otherwise 0.
  double param;
  std::array<const Node*, 3> args;
  // Symbols: which input vector (interned name) and which element.
  std::uint32_t symbol_group;
  std::uint32_t symbol_index;
  // Structural hash: depends only on the expression's content, never on
  // pointers or creation order, so it can order operands deterministically.
  std::uint64_t hash;
};

// A handle to a node. Cheap to copy; compares by node identity, which (thanks
// to hash-consing) is structural equality.
class Expr {
 public:
  Expr();  // the constant 0
  Expr(double value);  // NOLINT(google-explicit-constructor): lets 2.0 * x read naturally
  explicit Expr(const Node* node) : node_(node) {}

  const Node* node() const { return node_; }
  OpCode op() const;
  bool is_constant() const;
  bool is_constant(double value) const;
  bool is_symbol() const;
  double constant_value() const;  // precondition: is_constant()
  std::size_t arity() const { return node_->arity; }
  Expr arg(std::size_t i) const { return Expr(node_->args[i]); }

  friend bool operator==(Expr a, Expr b) { return a.node_ == b.node_; }
  friend bool operator!=(Expr a, Expr b) { return a.node_ != b.node_; }

 private:
  const Node* node_;
};

// Builds (or finds) the node `op(args...)` after simplification.
Expr make_expr(OpCode op, std::vector<Expr> args, double param = 0.0);

// A named input vector of symbols, e.g. the decision variables "x".
class SymbolVector {
 public:
  SymbolVector(std::string_view name, std::size_t size);
  const std::string& name() const { return name_; }
  std::size_t size() const { return elements_.size(); }
  Expr operator[](std::size_t i) const { return elements_.at(i); }
  const std::vector<Expr>& elements() const { return elements_; }

 private:
  std::string name_;
  std::vector<Expr> elements_;
};

// The interned name of a symbol's input vector and its element index.
const std::string& symbol_group_name(Expr symbol);
std::size_t symbol_element(Expr symbol);

// Number of nodes in the pool: lets tests prove that rebuilding allocates nothing.
std::size_t expression_pool_size();

// Arithmetic.
Expr operator+(Expr a, Expr b);
Expr operator-(Expr a, Expr b);
Expr operator*(Expr a, Expr b);
Expr operator/(Expr a, Expr b);
Expr operator-(Expr a);
Expr& operator+=(Expr& a, Expr b);
Expr& operator-=(Expr& a, Expr b);
Expr& operator*=(Expr& a, Expr b);

// Elementary functions (names follow <cmath> so generic code reads the same for
// double and Expr).
Expr pow(Expr base, int exponent);
Expr square(Expr x);
Expr sqrt(Expr x);
Expr exp(Expr x);
Expr log(Expr x);
Expr sin(Expr x);
Expr cos(Expr x);
Expr tan(Expr x);
Expr atan2(Expr y, Expr x);
Expr tanh(Expr x);
Expr abs(Expr x);
Expr fabs(Expr x);
Expr min(Expr a, Expr b);
Expr max(Expr a, Expr b);
// sin(x)/x with its limit 1 at x = 0; its derivatives are exact at 0 too.
Expr sinc(Expr x);
// d^order/dx^order sinc(x); order 0 is sinc itself.
Expr sinc_derivative(Expr x, int order);

// Comparisons yield 1.0 (true) or 0.0 (false); select treats any nonzero
// condition as true. Derivatives never flow through a condition.
Expr operator<(Expr a, Expr b);
Expr operator<=(Expr a, Expr b);
Expr operator>(Expr a, Expr b);
Expr operator>=(Expr a, Expr b);
Expr equal(Expr a, Expr b);
Expr select(Expr condition, Expr if_true, Expr if_false);

// Number of operations if the DAG were expanded as a tree: shows what hash-consing saves.
std::size_t tree_size(Expr e);

// A readable infix rendering, for error messages and tests.
std::string to_string(Expr e);

}  // namespace rumex::gen
