// Solves any generated NLP (a rumex_nlp descriptor) with Ipopt and exact
// Hessians. Built once, solved many times: the Ipopt application, its options
// and all buffers are created in the constructor, so a solve allocates only
// what Ipopt itself allocates.
#pragma once

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rumex/nlp/ipopt_timers.hpp"
#include "rumex_nlp.h"

namespace rumex::nlp {

enum class SolveStatus {
  kSolved,
  kSolvedToAcceptableLevel,
  kInfeasible,
  kMaxIterations,
  kTimeBudgetExceeded,  // stopped by set_time_budget()
  kFailed,              // any other Ipopt failure (restoration failed, NaN, ...)
};

const char* to_string(SolveStatus status);

// rumex's own sparse LDL^T (SuiteSparse AMD + LDL, runtime/linsolve): no
// allocation per factorization and safe on two threads, unlike MUMPS.
inline constexpr const char* kSuiteSparseLinearSolver = "suitesparse";

struct IpoptOptions {
  int print_level = 0;   // Ipopt's verbosity, 0 (silent) .. 12
  int max_iter = 3000;
  double tol = 1e-8;
  // kSuiteSparseLinearSolver, or any linear solver Ipopt knows ("mumps").
  std::string linear_solver = kSuiteSparseLinearSolver;
  // The clock behind Ipopt's internal timers, process-wide (ipopt_timers.hpp):
  // kStock spends a system call per timer, about half of a warm NMPC solve here.
  IpoptClock clock = IpoptClock::kWallclock;
  // Any further Ipopt options, by Ipopt's own names; applied after the above.
  std::map<std::string, std::string> string_options;
  std::map<std::string, int> integer_options;
  std::map<std::string, double> numeric_options;
};

// A primal-dual point, as Ipopt returns it and takes it back for a warm start.
struct PrimalDual {
  std::vector<double> x;         // [n]
  std::vector<double> lambda_g;  // [m] constraint multipliers
  std::vector<double> z_lower;   // [n] lower-bound multipliers (>= 0)
  std::vector<double> z_upper;   // [n] upper-bound multipliers (>= 0)
};

struct SolveResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string ipopt_status;  // Ipopt's own return code, for logs
  int iterations = 0;
  // Of those, iterations in Ipopt's restoration phase (it minimises the
  // constraint violation when the line search finds no acceptable step): a
  // sign the solve struggled, and an entry far dearer than an iteration.
  int restoration_iterations = 0;
  // The barrier parameter of the last iterate: where a solve cut short
  // resumes (a warm start at a smaller one would undo its centring).
  double barrier_mu = 0.0;
  double objective = 0.0;
  PrimalDual solution;         // the last iterate, also when the solve failed
  std::vector<double> g;       // [m] constraint values at solution.x
  double wall_time_s = 0.0;    // whole solve, including Ipopt's set-up
  double eval_time_s = 0.0;    // of that, time in the generated functions
  double linear_solver_time_s = 0.0;  // and in the linear solver (ours only; 0 with MUMPS)
  bool success() const {
    return status == SolveStatus::kSolved || status == SolveStatus::kSolvedToAcceptableLevel;
  }
};

class IpoptSolver {
 public:
  // `nlp` must outlive the solver (generated descriptors are static). Throws
  // std::invalid_argument for an ABI mismatch or an option Ipopt rejects.
  explicit IpoptSolver(const rumex_nlp& nlp, const IpoptOptions& options = {});
  ~IpoptSolver();
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  const rumex_nlp& nlp() const;

  // Parameter vector p [np]; starts at the descriptor's defaults.
  void set_parameters(std::span<const double> p);
  std::span<const double> parameters() const;

  // Tightens variable i's upper bound to min(value, the descriptor's bound)
  // for the next solves (e.g. a speed limit that depends on where the robot
  // is); never loosens it. Throws std::out_of_range for i outside [0, n),
  // std::invalid_argument for a NaN value or one that is not above the lower
  // bound (a fixed variable would change the problem's structure).
  void set_upper_bound(int i, double value);
  std::span<const double> upper_bounds() const;

  // Cold start from x [n] (default: the descriptor's x_init); clears any warm start.
  void set_initial_point(std::span<const double> x);
  // Primal-dual warm start for the next solves (Ipopt's warm_start_init_point).
  void set_warm_start(const PrimalDual& start);
  void clear_warm_start();

  // Stop a solve within this much wall time: checked after every iteration,
  // it stops the solve once the next iteration, as long as the longest one so
  // far, would end past the budget (Ipopt 3.11 has no time limit of its own);
  // in the restoration phase, as long as the recent solves' restoration
  // iterations too, which are dearer than the ones before it. Overshoot is
  // then Ipopt's start-up plus one unusually long iteration.
  // 0 or less: no budget.
  void set_time_budget(double seconds);
  // Stop a solve after this many iterations as if its time had run out
  // (SolveStatus::kTimeBudgetExceeded): a deadline that does not depend on
  // the machine's speed, for tests and to play a slower computer. Unlike
  // Ipopt's max_iter, which ends a solve as failed. 0 or less: none.
  void set_iteration_budget(int iterations);

  // Changes an Ipopt option between solves.
  void set_option(const std::string& name, const std::string& value);
  void set_option(const std::string& name, int value);
  void set_option(const std::string& name, double value);

  SolveResult solve();
  // What the first solve would pay once, done now: Ipopt's set-up of the
  // problem's structure and the linear solver's ordering and analysis (2.5-3
  // ms for the NMPC, more than a 2 ms deadline), by a solve from the current
  // start stopped before its first iteration; and the first entry into
  // Ipopt's restoration phase, which builds that phase's objects, by two
  // iterations of a solve that starts there. Later solves are unchanged.
  void prepare();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rumex::nlp
