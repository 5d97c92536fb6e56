// Emitted C: it compiles with the strict C99 flags, computes what the
// interpreter computes, and is byte-for-byte deterministic.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>

#include <random>

#include "expression_cases.hpp"
#include "hs071/hs071.hpp"
#include "rumex/gen/c_emitter.hpp"
#include "rumex/gen/c_loader.hpp"
#include "rumex/gen/derivatives.hpp"
#include "rumex/gen/nlp.hpp"
#include "rumex/gen/templates.hpp"

using namespace rumex::gen;

namespace {

// Value, gradient and Hessian (lower triangle) of every output of one case.
Function derivative_function(const rumex::test::ExpressionCase& c, const std::string& name) {
  const SymbolVector v("v", c.inputs);
  const std::vector<Expr> outputs = c.symbolic(v.elements());
  Expr weighted = 0.0;  // a fixed combination, as in a Lagrangian
  for (std::size_t k = 0; k < outputs.size(); ++k) weighted += (1.0 + 0.5 * static_cast<double>(k)) * outputs[k];
  return Function(name, {v},
                  {FunctionOutput::dense("y", outputs), FunctionOutput::sparse("jac", jacobian(outputs, v.elements())),
                   FunctionOutput::sparse("hess", hessian_lower(weighted, v.elements()))});
}

using GeneratedFn = void (*)(const double*, double*, double*, double*, double*);

}  // namespace

TEST_CASE("generated C compiles with -std=c99 -pedantic -Werror and matches the interpreter", "[emit][c]") {
  const auto cases = rumex::test::expression_cases();
  CModuleSpec spec{"battery", "Test module: every operation of the table.", {}, "", "", ""};
  for (std::size_t i = 0; i < cases.size(); ++i) spec.functions.push_back(derivative_function(cases[i], "case" + std::to_string(i)));
  const EmittedModule module = emit_c_module(spec);
  const LoadedCModule loaded({abi_header(), module.header, module.source});  // throws on any diagnostic

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> work(module.work_size);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Function& f = spec.functions[i];
    auto generated = loaded.function<GeneratedFn>(f.name());
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<double> point(cases[i].inputs);
      for (double& x : point) x = uniform(rng);
      if (trial == 0) std::fill(point.begin(), point.end(), 0.0);  // sinc at 0, kinks of abs
      const auto expected = f.evaluate({point});
      std::vector<std::vector<double>> actual;
      for (const auto& out : expected) actual.emplace_back(out.size(), -99.0);
      generated(point.data(), actual[0].data(), actual[1].data(), actual[2].data(), work.data());
      for (std::size_t k = 0; k < expected.size(); ++k)
        for (std::size_t e = 0; e < expected[k].size(); ++e) {
          INFO(f.name() << " output " << k << " element " << e);
          CHECK(std::fabs(actual[k][e] - expected[k][e]) <= 1e-14 * std::max(1.0, std::fabs(expected[k][e])));
        }
    }
  }
}

TEST_CASE("a NULL output is skipped, and the others come out the same to the bit", "[emit][c]") {
  // Every expression case, each output left out in turn: the others equal
  // the run with all three, and the work array's own length is enough (the
  // discarded values go into it, not past it: guard cells stay untouched).
  const auto cases = rumex::test::expression_cases();
  CModuleSpec spec{"null_outputs", "Test module.", {}, "", "", ""};
  for (std::size_t i = 0; i < cases.size(); ++i) spec.functions.push_back(derivative_function(cases[i], "case" + std::to_string(i)));
  const EmittedModule module = emit_c_module(spec);
  const LoadedCModule loaded({abi_header(), module.header, module.source});
  constexpr std::size_t kGuards = 16;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO("case " << i);
    const auto f = loaded.function<GeneratedFn>("case" + std::to_string(i));
    const Function& symbolic = spec.functions[i];
    std::vector<double> point(cases[i].inputs, 0.5);
    std::array<std::vector<double>, 3> all;
    for (std::size_t k = 0; k < 3; ++k) all[k].assign(symbolic.outputs()[k].values.size() + 1, 0.0);
    std::vector<double> work(module.work_size + kGuards, NAN);
    f(point.data(), all[0].data(), all[1].data(), all[2].data(), work.data());
    for (std::size_t skipped = 0; skipped < 3; ++skipped) {
      std::array<std::vector<double>, 3> some;
      std::array<double*, 3> out{};
      for (std::size_t k = 0; k < 3; ++k) {
        some[k].assign(all[k].size(), 0.0);
        out[k] = k == skipped ? nullptr : some[k].data();
      }
      std::fill(work.begin(), work.end(), NAN);
      f(point.data(), out[0], out[1], out[2], work.data());
      for (std::size_t g = module.work_size; g < work.size(); ++g) CHECK(std::isnan(work[g]));
      for (std::size_t k = 0; k < 3; ++k)
        if (k != skipped) CHECK(std::memcmp(some[k].data(), all[k].data(), sizeof(double) * all[k].size()) == 0);
    }
  }
}

TEST_CASE("emission is deterministic and independent of what was built before", "[emit][determinism]") {
  const EmittedModule first = emit_nlp_module(rumex::models::hs071());
  // Build unrelated expressions over the same symbol names in between.
  const SymbolVector x("x", 4);
  for (int i = 0; i < 50; ++i) (void)(x[3] * x[2] * static_cast<double>(i) + sin(x[1] * x[0]));
  const EmittedModule second = emit_nlp_module(rumex::models::hs071());
  CHECK(first.source.text == second.source.text);
  CHECK(first.header.text == second.header.text);
  CHECK(first.source.text.find("hs071_nlp") != std::string::npos);
  CHECK(first.source.text.find("/work") == std::string::npos);  // no absolute paths
}

TEST_CASE("numbers are printed so that C reads them back exactly", "[emit]") {
  CHECK(c_double_literal(2.0) == "2.0");
  CHECK(c_double_literal(0.1) == "0.10000000000000001");
  CHECK(c_double_literal(-1e-300) == "-1e-300");
  CHECK(c_double_literal(1.0 / 3.0) == "0.33333333333333331");
  CHECK(c_double_literal(-INFINITY) == "-INFINITY");
  CHECK(std::stod(c_double_literal(1.0 / 3.0)) == 1.0 / 3.0);
}

TEST_CASE("a tiny function emits the expected C", "[emit][golden]") {
  const SymbolVector u("u", 2);
  const Function f("tiny", {u}, {FunctionOutput::dense("y", {sin(u[0]) + 2.0, u[1]})});
  const EmittedModule module = emit_c_module({"tiny_module", "Test.", {f}, "", "", ""});
  // One check of y per call: a NULL y is written into w after the tape's
  // one slot, and discarded.
  CHECK_THAT(module.source.text, Catch::Contains("void tiny(const double* u, double* y, double* w)\n"
                                                 "{\n"
                                                 "  double* const y_to = y ? y : w + 1;\n"
                                                 "  y_to[1] = u[1];\n"
                                                 "  w[0] = sin(u[0]);\n"
                                                 "  w[0] = w[0] + 2.0;\n"
                                                 "  y_to[0] = w[0];\n"
                                                 "}\n"));
  CHECK_THAT(module.header.text, Catch::Contains("#define TINY_MODULE_WORK_SIZE 3"));
}

TEST_CASE("templates and their callers cannot drift apart", "[emit][templates]") {
  CHECK_THROWS_WITH(fill_template("function.c.in", {{"name", "f"}, {"parameters", "void"}}),
                    Catch::Contains("function.c.in") && Catch::Contains("@body@"));
  CHECK_THROWS_WITH(fill_template("function.c.in", {{"name", "f"}, {"parameters", ""}, {"body", ""}, {"extra", ""}}),
                    Catch::Contains("no hole @extra@"));
  CHECK_THROWS_WITH(template_text("missing.c.in"), Catch::Contains("missing.c.in"));
}
