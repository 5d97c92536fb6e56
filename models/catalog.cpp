// The list of models; each entry says how to build its C files.
#include "catalog.hpp"

#include "dubins_segment/dubins_segment.hpp"
#include "hs071/hs071.hpp"
#include "unicycle/unicycle.hpp"
#include "unicycle_accel/unicycle_accel.hpp"
#include "rumex/gen/nlp.hpp"

namespace rumex::models {

rumex::gen::ModelCatalog catalog() {
  using rumex::gen::EmittedFile;
  auto nlp_files = [](const rumex::gen::NlpProblem& problem) {
    const auto module = rumex::gen::emit_nlp_module(problem);
    return std::vector<EmittedFile>{module.header, module.source};
  };
  return {
      {"hs071", "Hock-Schittkowski problem 71, Ipopt's textbook example", [=] { return nlp_files(hs071()); }},
      {"dubins_segment", "the artificial reference p(s) on one Dubins segment, alone", [] { return dubins_segment_module(); }},
      {"unicycle", "the paper's NMPC: unicycle, RK4, N = 20, dt = 0.1 s, artificial reference",
       [=] { return nlp_files(unicycle_nmpc()); }},
      {"unicycle_accel", "the same NMPC with v, omega as states and accelerations as inputs",
       [=] { return nlp_files(unicycle_accel_nmpc()); }},
  };
}

}  // namespace rumex::models
