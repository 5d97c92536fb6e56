// Ipopt callbacks forwarded to the generated C functions of a rumex_nlp.
#include "generated_tnlp.hpp"

#include <algorithm>
#include <cmath>

namespace rumex::nlp {
namespace {

// Ipopt treats |bound| >= 1e19 as "no bound" (nlp_lower/upper_bound_inf).
constexpr double kIpoptInfinity = 1e19;

double to_ipopt_bound(double b) { return std::clamp(b, -kIpoptInfinity, kIpoptInfinity); }

}  // namespace

GeneratedTnlp::GeneratedTnlp(TnlpState& state) : state_(state), work_(std::max(state.nlp->work_size, 1)) {}

template <class Call>
void GeneratedTnlp::timed(Call&& call) {
  const auto start = std::chrono::steady_clock::now();
  call();
  state_.eval_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool GeneratedTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                 IndexStyleEnum& index_style) {
  n = state_.nlp->n;
  m = state_.nlp->m;
  nnz_jac_g = state_.nlp->nnz_jac_g;
  nnz_h_lag = state_.nlp->nnz_hess_l;
  index_style = C_STYLE;
  return true;
}

bool GeneratedTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                    Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const rumex_nlp& nlp = *state_.nlp;
  for (Ipopt::Index i = 0; i < n; ++i) {
    x_l[i] = to_ipopt_bound(nlp.x_lower[i]);
    x_u[i] = to_ipopt_bound(state_.x_upper[i]);
  }
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = to_ipopt_bound(nlp.g_lower[i]);
    g_u[i] = to_ipopt_bound(nlp.g_upper[i]);
  }
  return true;
}

bool GeneratedTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                       Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                                       Ipopt::Number* lambda) {
  const PrimalDual& warm = state_.warm_start;
  if (init_x) std::copy_n(state_.use_warm_start ? warm.x.data() : state_.x_start.data(), n, x);
  if (init_z) {
    if (!state_.use_warm_start) return false;  // Ipopt asks only with warm_start_init_point
    std::copy_n(warm.z_lower.data(), n, z_L);
    std::copy_n(warm.z_upper.data(), n, z_U);
  }
  if (init_lambda) {
    if (!state_.use_warm_start) return false;
    std::copy_n(warm.lambda_g.data(), m, lambda);
  }
  return true;
}

bool GeneratedTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  timed([&] { state_.nlp->f(x, state_.p.data(), &obj_value, work_.data()); });
  return std::isfinite(obj_value);
}

bool GeneratedTnlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  timed([&] { state_.nlp->grad_f(x, state_.p.data(), grad_f, work_.data()); });
  return true;
}

bool GeneratedTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  timed([&] { state_.nlp->g(x, state_.p.data(), g, work_.data()); });
  return true;
}

bool GeneratedTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                               Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy_n(state_.nlp->jac_g_rows, nele_jac, iRow);
    std::copy_n(state_.nlp->jac_g_cols, nele_jac, jCol);
    return true;
  }
  timed([&] { state_.nlp->jac_g(x, state_.p.data(), values, work_.data()); });
  return true;
}

bool GeneratedTnlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                           const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow,
                           Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy_n(state_.nlp->hess_l_rows, nele_hess, iRow);
    std::copy_n(state_.nlp->hess_l_cols, nele_hess, jCol);
    return true;
  }
  timed([&] { state_.nlp->hess_l(x, state_.p.data(), &obj_factor, lambda, values, work_.data()); });
  return true;
}

bool GeneratedTnlp::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number /*objective*/,
                                          Ipopt::Number /*inf_pr*/, Ipopt::Number /*inf_du*/, Ipopt::Number mu,
                                          Ipopt::Number, Ipopt::Number,
                                          Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                          Ipopt::IpoptCalculatedQuantities*) {
  state_.iterations = iter;
  if (mode == Ipopt::RestorationPhaseMode) ++state_.restoration_iterations;
  // Also the restoration phase's own barrier (of order 1 where the main
  // problem's was 1e-7): a solve cut there resumes better at it, recentred,
  // than at the main problem's (every solve cut after 4 iterations: the
  // small field took 121.7 s that way, 91.2 s this way).
  state_.barrier_mu = mu;
  if (state_.iteration_budget > 0 && iter >= state_.iteration_budget) {
    state_.budget_exceeded = true;
    return false;
  }
  if (state_.time_budget_s > 0.0) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - state_.solve_start).count();
    const bool restoring = mode == Ipopt::RestorationPhaseMode;
    // Iteration 0 ends Ipopt's initialisation, which is no iteration's length.
    if (iter > 0) {
      const double iteration_s = std::chrono::duration<double>(now - state_.last_iteration_end).count();
      state_.longest_iteration_s = std::max(state_.longest_iteration_s, iteration_s);
      if (restoring) {
        auto& recent = state_.recent_restoration_iterations_s;
        recent[state_.next_restoration_slot] = iteration_s;
        state_.next_restoration_slot = (state_.next_restoration_slot + 1) % recent.size();
      }
    }
    state_.last_iteration_end = now;
    double next_iteration_s = state_.longest_iteration_s;
    if (restoring) {
      // The second longest of the recent ones: a single iteration the
      // machine stalled should not cut the next sixteen short.
      auto recent = state_.recent_restoration_iterations_s;
      std::nth_element(recent.begin(), recent.end() - 2, recent.end());
      next_iteration_s = std::max(next_iteration_s, recent[recent.size() - 2]);
    }
    if (elapsed + next_iteration_s > state_.time_budget_s) {
      state_.budget_exceeded = true;
      return false;  // Ipopt stops with User_Requested_Stop
    }
  }
  return true;
}

void GeneratedTnlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                      const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                      const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                                      const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  SolveResult& r = *state_.result;
  r.objective = obj_value;
  r.solution.x.assign(x, x + n);
  r.solution.z_lower.assign(z_L, z_L + n);
  r.solution.z_upper.assign(z_U, z_U + n);
  r.solution.lambda_g.assign(lambda, lambda + m);
  r.g.assign(g, g + m);
}

}  // namespace rumex::nlp
