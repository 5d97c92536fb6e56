// The list of models; each entry says how to build its C files.
#include "catalog.hpp"

#include "bicycle/bicycle.hpp"
#include "dubins_segment/dubins_segment.hpp"
#include "hs071/hs071.hpp"
#include "unicycle/unicycle.hpp"
#include "unicycle_accel/unicycle_accel.hpp"
#include "rumex/gen/nlp.hpp"

namespace rumex::models {

namespace {

using rumex::gen::EmittedFile;
using rumex::gen::GenerationSettings;

std::vector<EmittedFile> nlp_files(const rumex::gen::NlpProblem& problem) {
  const auto module = rumex::gen::emit_nlp_module(problem);
  return {module.header, module.source};
}

// An optimal-control model transcribed with the command line's horizon, dt
// and name over the model's own.
std::function<std::vector<EmittedFile>(const GenerationSettings&)> ocp(ShootingModel (*model)()) {
  return [model](const GenerationSettings& given) {
    ShootingModel m = model();
    ShootingSettings settings;
    if (given.horizon) settings.horizon = static_cast<std::size_t>(*given.horizon);
    if (given.dt_s) settings.dt_s = *given.dt_s;
    if (given.name) m.name = *given.name;
    return nlp_files(transcribe(m, settings));
  };
}

}  // namespace

rumex::gen::ModelCatalog catalog() {
  return {
      {"hs071", "Hock-Schittkowski problem 71, Ipopt's textbook example",
       [](const GenerationSettings&) { return nlp_files(hs071()); }},
      {"dubins_segment", "the artificial reference p(s) on one Dubins segment, alone",
       [](const GenerationSettings&) { return dubins_segment_module(); }},
      {"unicycle", "the paper's NMPC: unicycle, RK4, N = 20, dt = 0.1 s, artificial reference", ocp(unicycle_model),
       true},
      {"unicycle_accel", "the same NMPC with v, omega as states and accelerations as inputs",
       ocp(unicycle_accel_model), true},
      {"bicycle", "a car-like robot: kinematic bicycle, steering angle as a state, its rate as an input",
       ocp(bicycle_model), true},
  };
}

}  // namespace rumex::models
