// A model the runtime was not written for: the kinematic bicycle of
// models/bicycle (a steering angle that turns at a limited rate). Its
// generated derivatives pass Ipopt's checker, and it drives a tour through
// the same controller, follower and simulator, checked against its own rows.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "../../support/untimed_settings.hpp"
#include "bicycle_nlp.h"
#include "rumex/mission/metrics.hpp"
#include "rumex/nlp/ipopt_solver.hpp"
#include "rumex/nlp/ode_stepper.hpp"
#include "rumex/nmpc/ocp_layout.hpp"
#include "rumex/nmpc/segment_parameters.hpp"
#include "rumex/sim/closed_loop.hpp"

using namespace rumex;

TEST_CASE("the bicycle's generated derivatives pass Ipopt's second-order checker at rolled-out points",
          "[mission][model][bicycle][derivative-test]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-6.0, 6.0), angle(-3.0, 3.0), speed(0.0, 0.5), steer_rate(-0.2, 0.2),
      s(0.05, 0.95);
  nlp::OdeStepper stepper(bicycle_nlp);
  for (int trial = 0; trial < 3; ++trial) {
    const dubins::Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    std::vector<double> p(bicycle_nlp.p_default, bicycle_nlp.p_default + bicycle_nlp.np);
    const auto segment = nmpc::segment_parameters(dubins::shortest_path(a, b, 2.0));
    std::copy(segment.begin(), segment.end(), p.begin() + BICYCLE_NLP_P_SEGMENT);
    std::vector<double> state{a.x_m, a.y_m, a.heading_rad, 0.0};
    std::copy(state.begin(), state.end(), p.begin() + BICYCLE_NLP_P_X0);
    // Inputs at random, the states rolled out with the module's own ODE (one
    // RK4 step a sample, as the shooting rows).
    std::vector<double> z(bicycle_nlp.n, 0.0);
    for (int k = 0; k < BICYCLE_NLP_HORIZON; ++k) {
      const std::vector<double> input{speed(rng), steer_rate(rng)};
      stepper.step(state, input, BICYCLE_NLP_DT_S, 1, state);
      std::copy(input.begin(), input.end(), z.begin() + k * BICYCLE_NLP_STAGE_SIZE);
      std::copy(state.begin(), state.end(), z.begin() + k * BICYCLE_NLP_STAGE_SIZE + 2);
    }
    z[BICYCLE_NLP_X_S] = s(rng);
    const auto log = std::filesystem::temp_directory_path() / ("rumex_bicycle_derivative_test_" + std::to_string(trial));
    nlp::IpoptOptions options;
    options.max_iter = 0;
    options.string_options = {{"derivative_test", "second-order"}, {"output_file", log.string()}};
    options.integer_options = {{"file_print_level", 5}};
    options.numeric_options = {{"derivative_test_perturbation", 1e-7}};  // as for the unicycle (q_s = 1e4)
    {
      nlp::IpoptSolver solver(bicycle_nlp, options);
      solver.set_parameters(p);
      solver.set_initial_point(z);
      (void)solver.solve();
    }
    std::stringstream text;
    text << std::ifstream(log).rdbuf();
    std::filesystem::remove(log);
    INFO("trial " << trial << "\n" << text.str().substr(0, 4000));
    CHECK_THAT(text.str(), Catch::Contains("Starting derivative checker for second derivatives"));
    CHECK_THAT(text.str(), Catch::Contains("No errors detected by derivative checker"));
  }
}

TEST_CASE("the bicycle drives a tour at its turning radius and keeps its own limits", "[mission][model][bicycle]") {
  // The ten-weed tour's first five weeds, four times as large, at a radius of
  // 2 m (the bicycle's r_min is 1.5 m): straight, a quarter turn, a half turn.
  constexpr double pi = std::numbers::pi;
  const std::vector<dubins::Pose> poses = {
      {0.0, 0.0, 0.0}, {8.0, 0.0, 0.0}, {12.0, 4.0, pi / 2}, {8.0, 8.0, pi}, {9.2, 8.0, 0.0}, {16.0, 12.0, 0.5}};
  std::vector<dubins::Path> tour;
  for (std::size_t i = 1; i < poses.size(); ++i) tour.push_back(dubins::shortest_path(poses[i - 1], poses[i], 2.0));

  nmpc::NmpcController controller(bicycle_nlp, test::untimed());
  REQUIRE(controller.layout().nx == 4);  // x, y, heading, steer
  sim::SimulationSettings settings;
  settings.follower.turning_radius_m = 2.0;  // its own retries and rejoins
  const sim::SimulationResult result = sim::simulate(controller, tour, {0.0, 0.0, 0.0, 0.0}, settings);
  REQUIRE(result.finished);
  REQUIRE(result.visits.size() == tour.size());
  for (const auto& v : result.visits) {
    CHECK_FALSE(v.missed);
    CHECK(v.final_error_m <= 0.05);
  }
  CHECK(result.solver_failures == 0);
  // Its own rows (input rate, turning radius on the steering angle) and
  // bounds, as the run's metrics check them.
  CHECK(mission::constraint_violations(result, mission::input_limits(bicycle_nlp, {})) == 0);
  // It steered: the turns were driven on the steering angle, within its lock.
  double widest_steer = 0.0;
  for (const auto& row : result.log) widest_steer = std::max(widest_steer, std::fabs(row.state[3]));
  CHECK(widest_steer > 0.3);
  CHECK(widest_steer <= std::atan(1.0 / 1.5) + 1e-6);
}
