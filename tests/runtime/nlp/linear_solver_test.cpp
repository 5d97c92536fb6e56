// rumex's SuiteSparse LDL^T under Ipopt, against MUMPS: same iterates and
// optimum on HS071, two solves on two threads at once, and the clock swap.
#include <catch2/catch.hpp>

#include <thread>
#include <vector>

#include "hs071_nlp.h"
#include "rumex/nlp/ipopt_solver.hpp"
#include "rumex/nlp/ipopt_timers.hpp"

using namespace rumex::nlp;

namespace {

SolveResult solve_hs071(const std::string& linear_solver) {
  IpoptOptions options;
  options.linear_solver = linear_solver;
  IpoptSolver solver(hs071_nlp, options);
  return solver.solve();
}

}  // namespace

TEST_CASE("HS071 with our LDL^T takes MUMPS's iterations to MUMPS's optimum", "[nlp][linear-solver]") {
  const SolveResult mumps = solve_hs071("mumps");
  const SolveResult ours = solve_hs071(kSuiteSparseLinearSolver);
  REQUIRE(mumps.status == SolveStatus::kSolved);
  REQUIRE(ours.status == SolveStatus::kSolved);
  CHECK(ours.iterations == mumps.iterations);
  CHECK(ours.objective == Approx(mumps.objective).epsilon(1e-12));
  for (int i = 0; i < hs071_nlp.n; ++i) CHECK(ours.solution.x[i] == Approx(mumps.solution.x[i]).epsilon(1e-9));
  for (int j = 0; j < hs071_nlp.m; ++j)
    CHECK(ours.solution.lambda_g[j] == Approx(mumps.solution.lambda_g[j]).epsilon(1e-7));
}

TEST_CASE("two Ipopt solves on two threads at once give the one-thread results bit for bit", "[nlp][threads]") {
  const SolveResult alone = solve_hs071(kSuiteSparseLinearSolver);
  REQUIRE(alone.success());
  std::vector<int> mismatches(2, 0);
  auto worker = [&](int which) {
    IpoptSolver solver(hs071_nlp);  // default: our linear solver
    for (int repeat = 0; repeat < 40; ++repeat) {
      solver.set_initial_point(std::vector<double>(hs071_nlp.x_init, hs071_nlp.x_init + hs071_nlp.n));
      const SolveResult r = solver.solve();
      if (r.iterations != alone.iterations || r.solution.x != alone.solution.x ||
          r.solution.lambda_g != alone.solution.lambda_g)
        ++mismatches[which];
    }
  };
  std::thread first(worker, 0), second(worker, 1);
  first.join();
  second.join();
  CHECK(mismatches == std::vector<int>{0, 0});
}

TEST_CASE("Ipopt's clock is ours, and either clock gives the same solve", "[nlp][clock]") {
  CHECK(ipopt_clock_is_ours());
  IpoptOptions stock;
  stock.clock = IpoptClock::kStock;
  SolveResult with_stock;
  {
    IpoptSolver solver(hs071_nlp, stock);
    CHECK(ipopt_clock() == IpoptClock::kStock);
    with_stock = solver.solve();
  }
  IpoptSolver solver(hs071_nlp);  // kWallclock by default
  CHECK(ipopt_clock() == IpoptClock::kWallclock);
  const SolveResult with_wallclock = solver.solve();
  REQUIRE(with_stock.success());
  CHECK(with_wallclock.solution.x == with_stock.solution.x);
  CHECK(with_wallclock.iterations == with_stock.iterations);
}
