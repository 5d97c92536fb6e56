// NlpProblem: validation of bounds and named blocks, and what the header says.
#include <catch2/catch.hpp>

#include "rumex/gen/nlp.hpp"

using namespace rumex::gen;

TEST_CASE("named blocks and constants appear in the module header", "[nlp][layout]") {
  NlpProblem nlp("layout", 4, 3);
  nlp.set_objective(square(nlp.x()[0]) + nlp.p()[2] * nlp.x()[3]);
  nlp.name_variables("u", 0, 2);
  nlp.name_parameters("gain", 2, 1);
  nlp.define_constant("horizon", 20);
  nlp.define_constant("dt_s", 0.1);
  const std::string header = emit_nlp_module(nlp).header.text;
  CHECK_THAT(header, Catch::Contains("#define LAYOUT_NLP_X_U 0\n#define LAYOUT_NLP_X_U_SIZE 2\n"));
  CHECK_THAT(header, Catch::Contains("#define LAYOUT_NLP_P_GAIN 2\n#define LAYOUT_NLP_P_GAIN_SIZE 1\n"));
  CHECK_THAT(header, Catch::Contains("#define LAYOUT_NLP_HORIZON 20\n"));
  CHECK_THAT(header, Catch::Contains("#define LAYOUT_NLP_DT_S 0.10000000000000001\n"));
}

TEST_CASE("a problem refuses inconsistent definitions, naming what is wrong", "[nlp][errors]") {
  NlpProblem nlp("bad", 3, 2);
  CHECK_THROWS_WITH(nlp.set_variable(0, 2.0, 1.0, 0.0), Catch::Contains("x[0]") && Catch::Contains("not an interval"));
  CHECK_THROWS_WITH(nlp.set_variable(5, 0.0, 1.0, 0.0), Catch::Contains("x[5] does not exist"));
  CHECK_THROWS_WITH(nlp.set_variable(1, 0.0, 1.0, std::nan("")), Catch::Contains("initial value"));
  CHECK_THROWS_WITH(nlp.add_constraint(nlp.x()[0], kInfinity, kInfinity), Catch::Contains("g[0]"));
  nlp.name_variables("a", 0, 2);
  CHECK_THROWS_WITH(nlp.name_variables("b", 1, 2), Catch::Contains("overlaps block a"));
  CHECK_THROWS_WITH(nlp.name_variables("A", 2, 1), Catch::Contains("named twice"));
  CHECK_THROWS_WITH(nlp.name_parameters("q", 1, 2), Catch::Contains("does not fit"));
  CHECK_THROWS_WITH(NlpProblem("not valid", 1, 0), Catch::Contains("not a C identifier"));
}

TEST_CASE("rows say what they are, and an ode names its states and inputs, in the module's descriptor",
          "[nlp][layout]") {
  NlpProblem nlp("kinds", 2, 0);
  nlp.set_objective(square(nlp.x()[0]));
  nlp.add_constraint(nlp.x()[0] - nlp.x()[1], 0.0, 0.0, "dynamics");
  nlp.add_constraint(nlp.x()[1], 0.0, 1.0);  // left unnamed
  const SymbolVector state("state", 1), input("input", 1);
  nlp.set_ode({state, input, {input[0]}, {"v"}, {"m/s"}, {"a"}, {"m/s^2"}});
  const std::string source = emit_nlp_module(nlp).source.text;
  CHECK_THAT(source, Catch::Contains("static const char* const kinds_nlp_g_kinds[2] = {\n  \"dynamics\",\n  \"\",\n};"));
  CHECK_THAT(source, Catch::Contains(".g_kinds = kinds_nlp_g_kinds,"));
  CHECK_THAT(source, Catch::Contains(".input_units = kinds_nlp_input_units,"));

  NlpProblem unnamed("unnamed", 1, 0);
  unnamed.add_constraint(unnamed.x()[0], 0.0, 1.0);
  CHECK_THAT(emit_nlp_module(unnamed).source.text, Catch::Contains(".g_kinds = NULL,"));
}

TEST_CASE("a row's kind and an ode's names are checked before they reach C", "[nlp][errors]") {
  NlpProblem nlp("bad_labels", 2, 0);
  CHECK_THROWS_WITH(nlp.add_constraint(nlp.x()[0], 0.0, 1.0, "say \"hi\""), Catch::Contains("g[0] kind"));
  CHECK_THROWS_WITH(nlp.add_constraint(nlp.x()[0], 0.0, 1.0, "a,b"), Catch::Contains("commas"));
  const SymbolVector state("state", 2), input("input", 1);
  CHECK_THROWS_WITH(nlp.set_ode({state, input, {input[0], input[0]}, {"x"}, {}, {}, {}}),
                    Catch::Contains("one per state and input"));
}

TEST_CASE("a block says what its elements are, in the descriptor's table and beside its macros", "[nlp][layout]") {
  NlpProblem nlp("described", 2, 4);
  nlp.set_objective(square(nlp.x()[0]));
  nlp.name_parameters("slot", 0, 4, "centre x, centre y, radius, enabled");
  nlp.name_variables("u", 0, 2);  // undescribed
  const EmittedModule module = emit_nlp_module(nlp);
  CHECK_THAT(module.header.text,
             Catch::Contains("/* p.slot: centre x, centre y, radius, enabled */\n#define DESCRIBED_NLP_P_SLOT 0\n"));
  CHECK_THAT(module.source.text, Catch::Contains("{.name = \"slot\", .offset = 0, .size = 4, .description = \"centre x, "
                                                 "centre y, radius, enabled\"},"));
  CHECK_THAT(module.source.text, Catch::Contains("{.name = \"u\", .offset = 0, .size = 2, .description = NULL},"));

  // It goes into a string literal and a comment: neither may be closed early.
  CHECK_THROWS_WITH(nlp.name_parameters("quoted", 0, 1, "a \"b\""), Catch::Contains("p.quoted description"));
  CHECK_THROWS_WITH(nlp.name_parameters("comment", 0, 1, "ends */ here"), Catch::Contains("*/"));
}

TEST_CASE("the definition hash moves with every label a runtime reads, not only with the arithmetic", "[nlp]") {
  struct Labels {
    std::string kind = "dynamics", state = "x", unit = "m", input = "v", description = "a gain";
  };
  const auto hash = [](const Labels& l) {
    NlpProblem nlp("hashed", 2, 1);
    nlp.set_objective(square(nlp.x()[0]));
    nlp.add_constraint(nlp.x()[0] - nlp.x()[1], 0.0, 0.0, l.kind);
    nlp.name_parameters("gain", 0, 1, l.description);
    const SymbolVector state("state", 1), input("input", 1);
    nlp.set_ode({state, input, {input[0]}, {l.state}, {l.unit}, {l.input}, {"m/s"}});
    return nlp.definition_hash();
  };
  const Labels base;
  CHECK(hash(base) == hash(Labels{}));
  const Labels kind{.kind = "fence"}, state{.state = "y"}, unit{.unit = "mm"}, input{.input = "w"},
      description{.description = "another gain"};
  for (const Labels* changed : {&kind, &state, &unit, &input, &description}) CHECK(hash(*changed) != hash(base));
}
