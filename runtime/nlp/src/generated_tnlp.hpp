// The Ipopt::TNLP that forwards every callback to a generated module's functions.
#pragma once

#include <IpTNLP.hpp>

#include <array>
#include <chrono>
#include <cstddef>
#include <vector>

#include "rumex/nlp/ipopt_solver.hpp"

namespace rumex::nlp {

// State shared between IpoptSolver and the TNLP it hands to Ipopt.
struct TnlpState {
  const rumex_nlp* nlp = nullptr;
  std::vector<double> p;
  std::vector<double> x_start;
  std::vector<double> x_upper;  // the descriptor's, or tighter (IpoptSolver::set_upper_bound)
  PrimalDual warm_start;
  bool use_warm_start = false;
  double time_budget_s = 0.0;
  int iteration_budget = 0;

  // Filled during a solve.
  std::chrono::steady_clock::time_point solve_start;
  bool budget_exceeded = false;
  // The longest iteration of this solve so far: the budget stops a solve
  // whose next iteration would likely end past it, not only one already past.
  std::chrono::steady_clock::time_point last_iteration_end;
  double longest_iteration_s = 0.0;
  // Kept across solves: the lengths of the last restoration-phase
  // iterations. Ipopt's restoration phase is entered from a solve's first
  // iterations, which are too few and too cheap to foretell its iterations,
  // two to three times as long (1.0-1.2 ms against 0.4 ms on the meadow).
  std::array<double, 16> recent_restoration_iterations_s{};
  std::size_t next_restoration_slot = 0;
  int iterations = 0;
  int restoration_iterations = 0;
  double barrier_mu = 0.0;
  double eval_time_s = 0.0;
  SolveResult* result = nullptr;
};

class GeneratedTnlp final : public Ipopt::TNLP {
 public:
  explicit GeneratedTnlp(TnlpState& state);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  // Runs a generated function and books its time as evaluation time.
  template <class Call>
  void timed(Call&& call);

  TnlpState& state_;
  std::vector<double> work_;
};

}  // namespace rumex::nlp
