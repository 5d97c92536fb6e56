// Hock & Schittkowski problem 71, the example of Ipopt's documentation: a small
// NLP with a known optimum, used to prove model -> C -> Ipopt end to end.
#pragma once

#include "rumex/gen/nlp.hpp"

namespace rumex::models {

//   minimize  x0 x3 (x0 + x1 + x2) + x2
//   s.t.      x0 x1 x2 x3 >= 25,  x0^2 + x1^2 + x2^2 + x3^2 = 40,  1 <= x <= 5
// Optimum f* = 17.0140173 at x* = (1, 4.74299963, 3.82114998, 1.37940829).
rumex::gen::NlpProblem hs071();

}  // namespace rumex::models
