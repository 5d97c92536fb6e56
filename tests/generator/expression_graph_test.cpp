// The expression DAG: hash-consing, simplification at construction, and the
// sharing it buys in the tape.
#include <catch2/catch.hpp>

#include "rumex/gen/expr.hpp"
#include "rumex/gen/function.hpp"
#include "rumex/gen/ops.hpp"
#include "rumex/gen/tape.hpp"

using namespace rumex::gen;

TEST_CASE("building the same expression twice allocates no new node", "[expr][hash-consing]") {
  const SymbolVector x("x", 2);
  auto build = [&] { return sin(x[0] * x[1]) + exp(x[0]) / (x[1] + 2.0); };
  const Expr first = build();
  const std::size_t nodes = expression_pool_size();
  const Expr second = build();
  CHECK(first == second);
  CHECK(expression_pool_size() == nodes);
  CHECK(SymbolVector("x", 2)[1] == x[1]);  // symbols are interned too
}

TEST_CASE("construction simplifies", "[expr][simplify]") {
  const SymbolVector s("s", 2);
  const Expr x = s[0], y = s[1];
  CHECK(x + 0.0 == x);
  CHECK(0.0 + x == x);
  CHECK(x * 1.0 == x);
  CHECK((x * 0.0).is_constant(0.0));
  CHECK((x - x).is_constant(0.0));
  CHECK(-(-x) == x);
  CHECK(x / 1.0 == x);
  CHECK((Expr(2.0) * 3.0 + 1.0).is_constant(7.0));  // constant folding
  CHECK(sin(Expr(0.0)).is_constant(0.0));
  CHECK(x * y == y * x);  // canonical order of commutative operands
  CHECK(x + y == y + x);
  CHECK(select(Expr(1.0), x, y) == x);
  CHECK(select(x < y, y, y) == y);
  CHECK(pow(x, 1) == x);
  CHECK(pow(x, 0).is_constant(1.0));
  CHECK(x + (-y) == x - y);
}

TEST_CASE("common sub-expressions are computed once", "[expr][cse]") {
  const SymbolVector x("x", 2);
  const Expr shared = sin(x[0] * x[1] + 1.0);
  // Written as a tree, `shared` would be evaluated four times.
  const Expr f = shared * shared + cos(shared) - shared / (x[0] + 2.0);
  const Function fn("cse", {x}, {FunctionOutput::dense("y", {f})});
  const Tape tape = record_tape(fn);
  CHECK(tree_size(f) == 18);
  CHECK(tape.compute_steps() == 9);
  const double value = fn.evaluate({{0.3, -0.4}})[0][0];
  const double s = std::sin(0.3 * -0.4 + 1.0);
  CHECK(value == Approx(s * s + std::cos(s) - s / 2.3).epsilon(1e-15));
}

TEST_CASE("dead work slots are reused", "[tape]") {
  const SymbolVector x("x", 100);
  Expr sum = 0.0;
  for (std::size_t i = 0; i < 100; ++i) sum += sin(x[i]) * cos(x[i]);
  const Tape tape = record_tape(Function("chain", {x}, {FunctionOutput::dense("y", {sum})}));
  CHECK(tape.compute_steps() == 399);  // 100 x (sin, cos, mul) + 99 adds
  CHECK(tape.work_size <= 3);
}

TEST_CASE("a function refuses symbols it does not take and bad names", "[function]") {
  const SymbolVector x("x", 1);
  const SymbolVector q("q", 1);
  const Function uses_q("uses_q", {x}, {FunctionOutput::dense("y", {x[0] * q[0]})});
  CHECK_THROWS_WITH(record_tape(uses_q), Catch::Contains("q[0]") && Catch::Contains("not among its inputs"));
  CHECK_THROWS_WITH(Function("bad name", {x}, {}), Catch::Contains("not a C identifier"));
  CHECK_THROWS_WITH(Function("f", {SymbolVector("w", 1)}, {}), Catch::Contains("reserved"));
}
