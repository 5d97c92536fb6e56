// The generic Ipopt runtime on HS071, generated from models/hs071: the known
// optimum, Ipopt's own derivative checker, warm starts and the time budget.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hs071_nlp.h"
#include "rumex/nlp/ipopt_solver.hpp"

using namespace rumex::nlp;

TEST_CASE("HS071 reaches its known optimum through the generated module", "[nlp][hs071]") {
  IpoptSolver solver(hs071_nlp);
  const SolveResult r = solver.solve();
  REQUIRE(r.status == SolveStatus::kSolved);
  CHECK(r.objective == Approx(17.0140173).epsilon(1e-8));
  const double x_star[] = {1.0, 4.74299963, 3.82114998, 1.37940829};
  for (int i = 0; i < 4; ++i) CHECK(r.solution.x[i] == Approx(x_star[i]).epsilon(1e-7));
  // Ipopt relaxes bounds by bound_relax_factor (default 1e-8) relative to the bound.
  CHECK(r.g[0] >= 25.0 * (1.0 - 1e-8) - 1e-12);
  CHECK(r.g[1] == Approx(40.0).epsilon(1e-10));
  CHECK(r.iterations > 0);
  CHECK(r.eval_time_s > 0.0);
  CHECK(r.eval_time_s < r.wall_time_s);
}

TEST_CASE("a tightened upper bound holds in the next solves, and a bound is never loosened", "[nlp][bounds]") {
  IpoptSolver solver(hs071_nlp);
  solver.set_upper_bound(1, 4.0);  // x1 is 4.743 at the free optimum, within [1, 5]
  const SolveResult tight = solver.solve();
  REQUIRE(tight.status == SolveStatus::kSolved);
  CHECK(tight.solution.x[1] <= 4.0 * (1.0 + 1e-8));
  CHECK(tight.objective > 17.0140173 + 1e-3);
  solver.set_upper_bound(1, 1e9);  // back to the module's own bound of 5, no further
  CHECK(solver.upper_bounds()[1] == 5.0);
  const SolveResult free = solver.solve();
  REQUIRE(free.status == SolveStatus::kSolved);
  CHECK(free.objective == Approx(17.0140173).epsilon(1e-8));
  CHECK_THROWS_AS(solver.set_upper_bound(4, 2.0), std::out_of_range);
  CHECK_THROWS_AS(solver.set_upper_bound(0, 1.0), std::invalid_argument);  // not above the lower bound 1
  CHECK_THROWS_AS(solver.set_upper_bound(0, NAN), std::invalid_argument);
}

TEST_CASE("iterations in the restoration phase are counted apart", "[nlp][restoration]") {
  IpoptSolver plain(hs071_nlp);
  const SolveResult direct = plain.solve();
  REQUIRE(direct.status == SolveStatus::kSolved);
  CHECK(direct.restoration_iterations == 0);  // HS071 from its standard start needs none

  IpoptOptions options;
  options.string_options = {{"start_with_resto", "yes"}};  // Ipopt's own way to force the phase
  IpoptSolver restored(hs071_nlp, options);
  const SolveResult r = restored.solve();
  REQUIRE(r.status == SolveStatus::kSolved);
  CHECK(r.restoration_iterations > 0);
  CHECK(r.restoration_iterations < r.iterations);  // it came back to the problem itself
  CHECK(r.objective == Approx(direct.objective).epsilon(1e-8));
}

TEST_CASE("prepare leaves the solves after it as they would have been", "[nlp][prepare]") {
  // prepare() runs a solve into the restoration phase and back out; none of
  // that may reach the next solve, nor undo an option the caller chose.
  for (const std::string start_with_resto : {"no", "yes"}) {
    IpoptOptions options;
    options.string_options = {{"start_with_resto", start_with_resto}};
    IpoptSolver unprepared(hs071_nlp, options);
    IpoptSolver prepared(hs071_nlp, options);
    prepared.prepare();
    for (int round = 0; round < 2; ++round) {
      const SolveResult a = unprepared.solve();
      const SolveResult b = prepared.solve();
      REQUIRE(a.status == SolveStatus::kSolved);
      CHECK(b.status == a.status);
      CHECK(b.iterations == a.iterations);
      CHECK(b.restoration_iterations == a.restoration_iterations);
      CHECK(b.solution.x == a.solution.x);
      CHECK(b.solution.lambda_g == a.solution.lambda_g);
    }
  }
}

TEST_CASE("Ipopt's second-order derivative checker finds no error in HS071", "[nlp][hs071][derivative-test]") {
  const auto log = std::filesystem::temp_directory_path() / "rumex_hs071_derivative_test.txt";
  IpoptOptions options;
  options.max_iter = 0;  // check at the starting point only
  options.string_options = {{"derivative_test", "second-order"}, {"output_file", log.string()}};
  options.integer_options = {{"file_print_level", 5}};
  options.numeric_options = {{"derivative_test_perturbation", 1e-7}, {"point_perturbation_radius", 0.5}};
  {
    IpoptSolver solver(hs071_nlp, options);
    (void)solver.solve();
  }
  std::stringstream text;
  text << std::ifstream(log).rdbuf();
  std::filesystem::remove(log);
  INFO(text.str());
  CHECK_THAT(text.str(), Catch::Contains("Starting derivative checker for second derivatives"));
  CHECK_THAT(text.str(), Catch::Contains("No errors detected by derivative checker"));
}

TEST_CASE("a primal-dual warm start from the optimum converges at once", "[nlp][warm-start]") {
  IpoptSolver solver(hs071_nlp);
  const SolveResult cold = solver.solve();
  REQUIRE(cold.success());
  solver.set_warm_start(cold.solution);
  solver.set_option("mu_init", 1e-9);
  solver.set_option("warm_start_bound_push", 1e-9);
  solver.set_option("warm_start_mult_bound_push", 1e-9);
  const SolveResult warm = solver.solve();
  REQUIRE(warm.success());
  CHECK(warm.iterations < cold.iterations / 2);
  CHECK(warm.objective == Approx(cold.objective).epsilon(1e-9));
}

TEST_CASE("the time budget stops a solve and says so", "[nlp][time-budget]") {
  IpoptSolver solver(hs071_nlp);
  solver.set_time_budget(1e-9);
  const SolveResult r = solver.solve();
  CHECK(r.status == SolveStatus::kTimeBudgetExceeded);
  CHECK(r.ipopt_status == "User_Requested_Stop");
  CHECK_FALSE(r.success());
}

TEST_CASE("the solver rejects wrong sizes and unknown options", "[nlp][errors]") {
  IpoptSolver solver(hs071_nlp);
  const std::vector<double> three(3, 1.0);
  CHECK_THROWS_WITH(solver.set_initial_point(three), Catch::Contains("expected 4 values, got 3"));
  CHECK_THROWS_WITH(solver.set_parameters(three), Catch::Contains("expected 0 values"));
  CHECK_THROWS_WITH(solver.set_option("no_such_option", 1), Catch::Contains("no_such_option"));
  IpoptOptions bad;
  bad.string_options = {{"linear_solver", "not_a_solver"}};
  CHECK_THROWS_AS(IpoptSolver(hs071_nlp, bad), std::invalid_argument);
}
