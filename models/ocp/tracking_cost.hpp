// The stage cost of the models that steer by their inputs (the unicycle, the
// bicycle): the paper's quartic terms on the pose error and the inputs, a
// small quadratic term beside them, and the distance pull.
#pragma once

#include "ocp/distance_pull.hpp"

namespace rumex::models {

// ||x - p(s)||_Q^4 + ||u||_R^4 (the paper) + w (||x - p(s)||_Q^2 + ||u||_R^2)
//     + w_d (sqrt(|pos - p(s)|^2 + d^2) - d),
// with Q on the pose (x, y, heading), R on the first two inputs.
// The quartic terms have a zero Hessian at the target and at rest: the pull
// vanishes as the robot nears p(1), it creeps, and Ipopt's iterations climb
// there. A small quadratic term (w = 1e-3, a few percent of the quartic at
// half a metre) keeps the curvature and barely changes the paper's behaviour
// away from the target. The distance term (w_d = 3, d = 5 cm), with the
// progress reward on s in the offset cost, is what ends the crawl (issue
// 17): see distance_pull.hpp. w = w_d = w_p = 0 restores the paper's cost
// exactly.
inline rumex::gen::Expr pose_and_input_cost(const Vec& x, const Vec& u, const SymbolicPose& ref,
                                            const ParameterView& p) {
  const rumex::gen::Expr ex = x[0] - ref.x, ey = x[1] - ref.y, eh = x[2] - ref.heading;
  const rumex::gen::Expr state = p("Q")[0] * square(ex) + p("Q")[1] * square(ey) + p("Q")[2] * square(eh);
  const rumex::gen::Expr input = p("R")[0] * square(u[0]) + p("R")[1] * square(u[1]);
  return square(state) + square(input) + p("quadratic_weight")[0] * (state + input) + distance_pull(ex, ey, p);
}

}  // namespace rumex::models
