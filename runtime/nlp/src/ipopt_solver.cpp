// IpoptSolver: options, parameters, warm starts and result bookkeeping around one
// Ipopt application that lives as long as the solver.
#include "rumex/nlp/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "generated_tnlp.hpp"
#include "suitesparse_registration.hpp"

namespace rumex::nlp {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kSolvedToAcceptableLevel: return "solved_to_acceptable_level";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kTimeBudgetExceeded: return "time_budget_exceeded";
    case SolveStatus::kFailed: return "failed";
  }
  return "unknown";
}

namespace {

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

SolveStatus classify(Ipopt::ApplicationReturnStatus s, bool budget_exceeded) {
  if (budget_exceeded && s == Ipopt::User_Requested_Stop) return SolveStatus::kTimeBudgetExceeded;
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::kSolvedToAcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return SolveStatus::kMaxIterations;
    default: return SolveStatus::kFailed;
  }
}

void require_size(std::span<const double> v, int expected, const char* what) {
  if (static_cast<int>(v.size()) != expected)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(expected) + " values, got " +
                                std::to_string(v.size()));
}

}  // namespace

struct IpoptSolver::Impl {
  TnlpState state;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp;
  bool structure_known = false;
};

IpoptSolver::IpoptSolver(const rumex_nlp& nlp, const IpoptOptions& options) : impl_(std::make_unique<Impl>()) {
  if (nlp.abi_version != RUMEX_NLP_ABI_VERSION)
    throw std::invalid_argument("generated module " + std::string(nlp.name) + " was built for ABI version " +
                                std::to_string(nlp.abi_version) + ", this runtime speaks " +
                                std::to_string(RUMEX_NLP_ABI_VERSION) + ": regenerate it");
  TnlpState& s = impl_->state;
  s.nlp = &nlp;
  s.p.assign(nlp.p_default, nlp.p_default + nlp.np);
  s.x_start.assign(nlp.x_init, nlp.x_init + nlp.n);
  s.x_upper.assign(nlp.x_upper, nlp.x_upper + nlp.n);

  set_ipopt_clock(options.clock);
  impl_->app = IpoptApplicationFactory();
  impl_->app->RethrowNonIpoptException(false);
  set_option("sb", std::string("yes"));  // no banner
  set_option("print_level", options.print_level);
  set_option("max_iter", options.max_iter);
  set_option("tol", options.tol);
  if (options.linear_solver == kSuiteSparseLinearSolver) {
    // Ours answers to MA27's name. MC19 scaling would make Ipopt look for
    // Harwell's library, which Debian does not ship; the KKT systems here are
    // well scaled by construction.
    register_suitesparse_with_ipopt();
    set_option("linear_solver", std::string("ma27"));
    set_option("linear_system_scaling", std::string("none"));
    // Ipopt refines every solve at least once by default, which doubles the
    // back-solves. Ours already refines each solve to rounding level against
    // the matrix it factored; Ipopt still checks the residual of the full
    // system and refines when it exceeds residual_ratio_max. Measured on the
    // NMPC tour: the same 6228 iterations, 14 % fewer instructions.
    set_option("min_refinement_steps", 0);
    // Without pivoting, a multiplier row eliminated before the variables it
    // couples meets an exact zero pivot. Ipopt then adds a constraint
    // regularization delta_c and factorizes again, and does so from the
    // start only after three such iterations in a row: that was 2120 wasted
    // factorizations (a quarter) on the NMPC tour, three per solve. With
    // delta_c from the start (1e-8 mu^0.25, tiny) the regularized matrix is
    // what Ipopt factors in the end anyway: same 6228 iterations and results.
    set_option("perturb_always_cd", std::string("yes"));
  } else {
    set_option("linear_solver", options.linear_solver);
  }
  set_option("hessian_approximation", std::string("exact"));
  for (const auto& [name, value] : options.string_options) set_option(name, value);
  for (const auto& [name, value] : options.integer_options) set_option(name, value);
  for (const auto& [name, value] : options.numeric_options) set_option(name, value);
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::invalid_argument("Ipopt could not be initialised with these options");
  impl_->tnlp = new GeneratedTnlp(s);
}

IpoptSolver::~IpoptSolver() = default;

const rumex_nlp& IpoptSolver::nlp() const { return *impl_->state.nlp; }

void IpoptSolver::set_parameters(std::span<const double> p) {
  require_size(p, impl_->state.nlp->np, "set_parameters");
  impl_->state.p.assign(p.begin(), p.end());
}

std::span<const double> IpoptSolver::parameters() const { return impl_->state.p; }

void IpoptSolver::set_upper_bound(int i, double value) {
  const rumex_nlp& nlp = *impl_->state.nlp;
  if (i < 0 || i >= nlp.n) throw std::out_of_range("set_upper_bound: variable " + std::to_string(i) + " of " + std::to_string(nlp.n));
  if (!(value > nlp.x_lower[i]))
    throw std::invalid_argument("set_upper_bound: variable " + std::to_string(i) + " needs an upper bound above its lower one");
  impl_->state.x_upper[i] = std::min(value, nlp.x_upper[i]);
}

std::span<const double> IpoptSolver::upper_bounds() const { return impl_->state.x_upper; }

void IpoptSolver::set_initial_point(std::span<const double> x) {
  require_size(x, impl_->state.nlp->n, "set_initial_point");
  impl_->state.x_start.assign(x.begin(), x.end());
  clear_warm_start();
}

void IpoptSolver::set_warm_start(const PrimalDual& start) {
  const rumex_nlp& nlp = *impl_->state.nlp;
  require_size(start.x, nlp.n, "warm start x");
  require_size(start.lambda_g, nlp.m, "warm start lambda_g");
  require_size(start.z_lower, nlp.n, "warm start z_lower");
  require_size(start.z_upper, nlp.n, "warm start z_upper");
  impl_->state.warm_start = start;
  impl_->state.use_warm_start = true;
  set_option("warm_start_init_point", std::string("yes"));
}

void IpoptSolver::clear_warm_start() {
  impl_->state.use_warm_start = false;
  set_option("warm_start_init_point", std::string("no"));
}

void IpoptSolver::set_time_budget(double seconds) { impl_->state.time_budget_s = seconds; }

void IpoptSolver::set_iteration_budget(int iterations) { impl_->state.iteration_budget = iterations; }

void IpoptSolver::set_option(const std::string& name, const std::string& value) {
  if (!impl_->app->Options()->SetStringValue(name, value))
    throw std::invalid_argument("Ipopt rejected option " + name + " = " + value);
}

void IpoptSolver::set_option(const std::string& name, int value) {
  if (!impl_->app->Options()->SetIntegerValue(name, value))
    throw std::invalid_argument("Ipopt rejected option " + name + " = " + std::to_string(value));
}

void IpoptSolver::set_option(const std::string& name, double value) {
  if (!impl_->app->Options()->SetNumericValue(name, value))
    throw std::invalid_argument("Ipopt rejected option " + name + " = " + std::to_string(value));
}

SolveResult IpoptSolver::solve() {
  TnlpState& s = impl_->state;
  SolveResult result;
  s.result = &result;
  s.iterations = 0;
  s.restoration_iterations = 0;
  s.barrier_mu = 0.0;
  s.eval_time_s = 0.0;
  s.budget_exceeded = false;
  s.longest_iteration_s = 0.0;
  s.solve_start = std::chrono::steady_clock::now();
  const double linear_solver_before = suitesparse_seconds_on_this_thread();

  // After the first solve, ReOptimizeTNLP keeps Ipopt's algorithm objects
  // and, with warm_start_same_structure, the KKT structure and its analysis.
  const Ipopt::ApplicationReturnStatus status = impl_->structure_known ? impl_->app->ReOptimizeTNLP(impl_->tnlp)
                                                                       : impl_->app->OptimizeTNLP(impl_->tnlp);

  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.solve_start).count();
  if (!impl_->structure_known) {
    // The NLP's sparsity never changes: later solves may skip Ipopt's
    // structure set-up and the linear solver's ordering and analysis.
    set_option("warm_start_same_structure", std::string("yes"));
    impl_->structure_known = true;
  }
  result.eval_time_s = s.eval_time_s;
  result.linear_solver_time_s = suitesparse_seconds_on_this_thread() - linear_solver_before;
  result.iterations = s.iterations;
  result.restoration_iterations = s.restoration_iterations;
  result.barrier_mu = s.barrier_mu;
  result.status = classify(status, s.budget_exceeded);
  result.ipopt_status = ipopt_status_name(status);
  s.result = nullptr;
  return result;
}

void IpoptSolver::prepare() {
  if (impl_->structure_known) return;
  TnlpState& s = impl_->state;
  const double budget_s = s.time_budget_s;
  const int iteration_budget = s.iteration_budget;
  s.time_budget_s = 1e-300;  // stops at the first check, after the set-up
  solve();
  s.time_budget_s = 0.0;
  // Ipopt builds its restoration phase's objects (its problem, iterates and
  // their vectors) when a solve first enters it, and that first entry also
  // meets every page of that memory and that code for the first time: on the
  // meadow's budgeted tour it made the only step past 2.5 ms of a run (62
  // page faults in two iterations, 2.59 ms). Two iterations in it now.
  std::string start_with_resto = "no";  // Ipopt's default, unless the options set it
  impl_->app->Options()->GetStringValue("start_with_resto", start_with_resto, "");
  set_option("start_with_resto", std::string("yes"));
  s.iteration_budget = 2;
  solve();
  set_option("start_with_resto", start_with_resto);
  s.iteration_budget = iteration_budget;
  s.time_budget_s = budget_s;
}

}  // namespace rumex::nlp
