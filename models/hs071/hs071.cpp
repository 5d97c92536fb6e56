#include "hs071.hpp"

namespace rumex::models {

rumex::gen::NlpProblem hs071() {
  rumex::gen::NlpProblem nlp("hs071", 4, 0);
  const auto& x = nlp.x();
  nlp.set_objective(x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]);
  nlp.add_constraint(x[0] * x[1] * x[2] * x[3], 25.0, rumex::gen::kInfinity);
  nlp.add_constraint(square(x[0]) + square(x[1]) + square(x[2]) + square(x[3]), 40.0, 40.0);
  const double start[] = {1.0, 5.0, 5.0, 1.0};  // Ipopt's documented starting point
  for (std::size_t i = 0; i < 4; ++i) nlp.set_variable(i, 1.0, 5.0, start[i]);
  return nlp;
}

}  // namespace rumex::models
