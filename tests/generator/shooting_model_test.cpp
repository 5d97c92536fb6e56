// The transcription of models/ocp checks what a model says of itself before
// any C is written: its speed, and that each block says what it holds.
#include <catch2/catch.hpp>

#include "bicycle/bicycle.hpp"
#include "ocp/multiple_shooting.hpp"
#include "unicycle/unicycle.hpp"
#include "unicycle_accel/unicycle_accel.hpp"

using namespace rumex::models;

TEST_CASE("a model's forward speed is one input, or one state with the input that accelerates it",
          "[models][errors]") {
  const ShootingSettings settings;
  ShootingModel both = unicycle_model();
  both.speed_state = 1;
  both.acceleration_input = 0;
  CHECK_THROWS_WITH(transcribe(both, settings), Catch::Contains("model unicycle") && Catch::Contains("not both"));

  ShootingModel no_such_input = unicycle_model();
  no_such_input.speed_input = 2;
  CHECK_THROWS_WITH(transcribe(no_such_input, settings), Catch::Contains("speed_input is not one of its inputs"));

  ShootingModel unaccelerated = unicycle_accel_model();
  unaccelerated.acceleration_input.reset();
  CHECK_THROWS_WITH(transcribe(unaccelerated, settings), Catch::Contains("needs acceleration_input"));

  ShootingModel stray = unicycle_model();
  stray.acceleration_input = 0;  // with an input speed: means nothing
  CHECK_THROWS_WITH(transcribe(stray, settings), Catch::Contains("needs acceleration_input, and only it"));

  ShootingModel silent = unicycle_model();
  silent.speed_input.reset();  // no speed at all is allowed: no least-time estimate
  CHECK_NOTHROW(transcribe(silent, settings));
}

TEST_CASE("every block of the repository's optimal-control models says what it holds", "[models]") {
  for (ShootingModel (*model)() : {unicycle_model, unicycle_accel_model, bicycle_model}) {
    const rumex::gen::NlpProblem nlp = transcribe(model(), ShootingSettings{});
    for (const auto* blocks : {&nlp.variable_blocks(), &nlp.parameter_blocks()})
      for (const rumex::gen::NlpProblem::Block& b : *blocks) {
        INFO("model " << nlp.name() << ", block " << b.name);
        CHECK_FALSE(b.description.empty());
      }
  }
}
