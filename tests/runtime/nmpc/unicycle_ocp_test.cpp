// The generated unicycle NMPC (models/unicycle) under Ipopt: the derivative
// checker at random feasible points, and one solve from rest.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "rumex/dubins/dubins.hpp"
#include "rumex/nlp/ipopt_solver.hpp"
#include "rumex/nmpc/segment_parameters.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

constexpr int kN = UNICYCLE_NLP_HORIZON;
constexpr int kStage = UNICYCLE_NLP_STAGE_SIZE;

std::vector<double> parameters_for(const dubins::Path& path, const dubins::Pose& x0) {
  std::vector<double> p(unicycle_nlp.p_default, unicycle_nlp.p_default + unicycle_nlp.np);
  const auto segment = nmpc::segment_parameters(path);
  std::copy(segment.begin(), segment.end(), p.begin() + UNICYCLE_NLP_P_SEGMENT);
  p[UNICYCLE_NLP_P_X0 + 0] = x0.x_m;
  p[UNICYCLE_NLP_P_X0 + 1] = x0.y_m;
  p[UNICYCLE_NLP_P_X0 + 2] = x0.heading_rad;
  return p;
}

// A point that satisfies the shooting equations: random admissible inputs, and
// states rolled out with the same RK4 step.
std::vector<double> rollout_point(const dubins::Pose& x0, std::mt19937& rng) {
  std::uniform_real_distribution<double> v(0.0, 0.5), w(-1.0, 1.0), s(0.05, 0.95);
  std::vector<double> z(unicycle_nlp.n);
  double x[3] = {x0.x_m, x0.y_m, x0.heading_rad};
  const double dt = UNICYCLE_NLP_DT_S;
  for (int k = 0; k < kN; ++k) {
    const double u[2] = {v(rng), w(rng) * 0.9 * v(rng)};
    auto f = [&](const double* s_, double* d) { d[0] = u[0] * std::cos(s_[2]); d[1] = u[0] * std::sin(s_[2]); d[2] = u[1]; };
    double k1[3], k2[3], k3[3], k4[3], t[3];
    f(x, k1);
    for (int i = 0; i < 3; ++i) t[i] = x[i] + dt / 2 * k1[i];
    f(t, k2);
    for (int i = 0; i < 3; ++i) t[i] = x[i] + dt / 2 * k2[i];
    f(t, k3);
    for (int i = 0; i < 3; ++i) t[i] = x[i] + dt * k3[i];
    f(t, k4);
    for (int i = 0; i < 3; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    z[k * kStage + 0] = u[0];
    z[k * kStage + 1] = u[1];
    for (int i = 0; i < 3; ++i) z[k * kStage + 2 + i] = x[i];
  }
  z[UNICYCLE_NLP_X_S] = s(rng);
  return z;
}

}  // namespace

TEST_CASE("the generated NMPC passes Ipopt's second-order derivative checker at random feasible points",
          "[nmpc][derivative-test]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> position(-3.0, 3.0), angle(-3.0, 3.0);
  for (int trial = 0; trial < 4; ++trial) {
    // As in closed loop: the segment starts where the robot stands.
    const dubins::Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    const auto path = dubins::shortest_path(a, b, 0.5);
    const auto log = std::filesystem::temp_directory_path() / ("rumex_unicycle_derivative_test_" + std::to_string(trial));
    nlp::IpoptOptions options;
    options.max_iter = 0;
    options.string_options = {{"derivative_test", "second-order"}, {"output_file", log.string()}};
    options.integer_options = {{"file_print_level", 5}};
    // Forward differences err by eps |f| / h + h |f''| / 2. With q_s = 1e4 the
    // objective is ~1e3 here, so the best step is ~1e-7, not Ipopt's default
    // 1e-8 (tuned for |f| ~ 1). The checker's tolerance stays at its default.
    options.numeric_options = {{"derivative_test_perturbation", 1e-7}};
    {
      nlp::IpoptSolver solver(unicycle_nlp, options);
      solver.set_parameters(parameters_for(path, a));
      solver.set_initial_point(rollout_point(a, rng));
      (void)solver.solve();
    }
    std::stringstream text;
    text << std::ifstream(log).rdbuf();
    std::filesystem::remove(log);
    INFO("trial " << trial << ", word " << dubins::to_string(path.word) << "\n" << text.str().substr(0, 4000));
    CHECK_THAT(text.str(), Catch::Contains("Starting derivative checker for second derivatives"));
    CHECK_THAT(text.str(), Catch::Contains("No errors detected by derivative checker"));
  }
}

TEST_CASE("from rest at the start of a straight segment the NMPC drives forward", "[nmpc][solve]") {
  const dubins::Pose start{0.0, 0.0, 0.0};
  const auto path = dubins::shortest_path(start, {3.0, 0.0, 0.0}, 0.5);
  nlp::IpoptSolver solver(unicycle_nlp);
  solver.set_parameters(parameters_for(path, start));
  std::vector<double> z(unicycle_nlp.n, 0.0);  // at rest at the start, s = 0
  solver.set_initial_point(z);
  const auto r = solver.solve();
  INFO("status " << r.ipopt_status << ", iterations " << r.iterations);
  REQUIRE(r.success());
  const double v0 = r.solution.x[UNICYCLE_NLP_X_U0];
  CHECK(v0 > 0.0);
  CHECK(v0 <= 0.05 + 1e-8);                         // rate limit from rest
  CHECK(r.solution.x[UNICYCLE_NLP_X_S] > 0.0);      // the reference moved ahead
  CHECK(std::fabs(r.solution.x[UNICYCLE_NLP_X_U0 + 1]) <= 1e-6);  // no reason to turn
  for (int i = 0; i < UNICYCLE_NLP_TERMINAL_SLACKS; ++i)  // the terminal band is reachable: no slack
    CHECK(r.solution.x[UNICYCLE_NLP_X_TERMINAL_SLACK + i] <= 1e-6);
}

TEST_CASE("a terminal pose out of reach still solves: the slacks take what the limits cannot", "[nmpc][solve]") {
  // Measured in a noisy run: 5.3 cm before the end of a straight segment,
  // 4.4 mm to its right, heading 25 mrad further right, creeping forward. A
  // forward-only path of curvature at most 1/r_min = 2 /m takes out at most
  // about 2 mm of lateral offset over 5.3 cm while turning back to heading 0,
  // so no input sequence ends within the 1 mm band of the exact pose.
  const auto path = dubins::shortest_path({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.55);
  const dubins::Pose robot{2.947, -0.0044, -0.025};
  std::vector<double> p = parameters_for(path, robot);
  p[UNICYCLE_NLP_P_U_PREV + 0] = 0.031;
  p[UNICYCLE_NLP_P_U_PREV + 1] = 0.016;
  // The controller's cold start (NmpcController): every stage at the measured
  // state with the last input, s where the last prediction had it; and its
  // iteration limit.
  nlp::IpoptOptions options;
  options.max_iter = 200;
  nlp::IpoptSolver solver(unicycle_nlp, options);
  solver.set_parameters(p);
  std::vector<double> z(unicycle_nlp.n, 0.0);
  for (int k = 0; k < kN; ++k) {
    z[k * kStage + 2] = robot.x_m;
    z[k * kStage + 3] = robot.y_m;
    z[k * kStage + 4] = robot.heading_rad;
    z[k * kStage + 0] = 0.031;
    z[k * kStage + 1] = 0.016;
  }
  z[UNICYCLE_NLP_X_S] = 0.98;
  solver.set_initial_point(z);
  const auto r = solver.solve();
  INFO("status " << r.ipopt_status << ", iterations " << r.iterations);
  REQUIRE(r.success());
  double slack = 0.0;
  for (int i = 0; i < UNICYCLE_NLP_TERMINAL_SLACKS; ++i) slack += r.solution.x[UNICYCLE_NLP_X_TERMINAL_SLACK + i];
  CHECK(slack > 0.5);  // in tolerances: the pose misses its band by a visible part of a millimetre or more
  // And the miss is the least the limits allow, not a shortcut: the lateral
  // offset at the end is smaller than where the robot started.
  const int last = (kN - 1) * kStage + 2;
  CHECK(std::fabs(r.solution.x[last + 1]) < 0.0044);
}

TEST_CASE("cold solves from random points: our LDL^T and MUMPS reach the same optimum", "[nmpc][linear-solver]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(-3.0, 3.0), angle(-3.0, 3.0);
  int iterations_mumps = 0, iterations_ours = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const dubins::Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    const auto path = dubins::shortest_path(a, b, 0.5);
    const std::vector<double> start = rollout_point(a, rng);
    auto solve_with = [&](const std::string& linear_solver) {
      nlp::IpoptOptions options;
      options.linear_solver = linear_solver;
      nlp::IpoptSolver solver(unicycle_nlp, options);
      solver.set_parameters(parameters_for(path, a));
      solver.set_initial_point(start);
      return solver.solve();
    };
    const auto mumps = solve_with("mumps");
    const auto ours = solve_with(nlp::kSuiteSparseLinearSolver);
    INFO("trial " << trial << ", word " << dubins::to_string(path.word) << ": MUMPS " << mumps.ipopt_status << " in "
                  << mumps.iterations << ", ours " << ours.ipopt_status << " in " << ours.iterations);
    REQUIRE(mumps.success());
    CHECK(ours.success());
    CHECK(ours.objective == Approx(mumps.objective).epsilon(1e-6));
    iterations_mumps += mumps.iterations;
    iterations_ours += ours.iterations;
  }
  INFO("iterations over all trials: MUMPS " << iterations_mumps << ", ours " << iterations_ours);
  CHECK(iterations_ours <= iterations_mumps * 11 / 10);
}
