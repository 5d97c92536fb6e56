// Generator benchmark: a unicycle RK4 step chained over a horizon of N steps
// (multiple shooting, quartic costs), a stand-in for the NMPC transcription.
// For each N: time to build and differentiate, size of the emitted C, work
// array, and one evaluation of the generated Jacobian and Hessian.
//
//   generator_bench [--json FILE] [--emit DIR] [--blocked]
// --emit keeps the emitted C to read; --blocked orders variables all-u-then-all-x.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "rumex/gen/c_loader.hpp"
#include "unicycle/unicycle.hpp"
#include "rumex/gen/nlp.hpp"
#include "rumex_nlp.h"

using namespace rumex::gen;
using Clock = std::chrono::steady_clock;

namespace {

// Variables stage by stage, [u(0), x(1), u(1), x(2), ...], parameter x(0).
// Stage order keeps each stage's intermediates close to their uses; with all
// u first and all x after, the Hessian's work array grows with N (measured:
// 121, 242, 495, 989 doubles for N = 10..80) instead of staying flat.
NlpProblem chained_unicycle(int horizon, bool blocked) {
  const std::size_t n = 5 * static_cast<std::size_t>(horizon);
  NlpProblem nlp(fmt::format("chain{}", horizon), n, 3);
  auto u = [&](int k, int i) { return nlp.x()[blocked ? 2 * k + i : 5 * k + i]; };
  auto x = [&](int k, int i) {
    if (k == 0) return nlp.p()[i];
    return nlp.x()[blocked ? 2 * horizon + 3 * (k - 1) + i : 5 * (k - 1) + 2 + i];
  };
  const auto dynamics = rumex::models::unicycle_model().dynamics;  // the paper's unicycle
  Expr cost = 0.0;
  for (int k = 0; k < horizon; ++k) {
    const Expr state_cost = 0.1 * square(x(k, 0)) + 0.1 * square(x(k, 1)) + 0.01 * square(x(k, 2));
    const Expr input_cost = 0.1 * square(u(k, 0)) + 1.0 * square(u(k, 1));
    cost += square(state_cost) + square(input_cost);
    const auto next = rumex::models::rk4_step(dynamics, {x(k, 0), x(k, 1), x(k, 2)}, {u(k, 0), u(k, 1)}, 0.1);
    for (int i = 0; i < 3; ++i) nlp.add_constraint(x(k + 1, i) - next[i], 0.0, 0.0);
  }
  nlp.set_objective(cost);
  return nlp;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median wall time of one call, in microseconds.
template <class F>
double time_call(F&& call) {
  std::vector<double> samples;
  for (int batch = 0; batch < 21; ++batch) {
    const int reps = 200;
    const auto start = Clock::now();
    for (int r = 0; r < reps; ++r) call();
    samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count() / reps);
  }
  return median(samples);
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path, emit_dir;
  bool blocked = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else if (arg == "--blocked") {
      blocked = true;
    } else if (arg == "--emit" && i + 1 < argc) {
      emit_dir = argv[++i];
    } else {
      std::cerr << "usage: generator_bench [--json FILE] [--emit DIR] [--blocked]\n";
      return 2;
    }
  }

  std::string json = "[";
  std::cout << "| N | variables | constraints | nnz jac | nnz hess | build+diff+emit ms | C lines | work doubles | jac_g us | hess_l us |\n"
               "|---|---|---|---|---|---|---|---|---|---|\n";
  for (int horizon : {10, 20, 40, 80}) {
    const auto start = Clock::now();
    const NlpProblem nlp = chained_unicycle(horizon, blocked);
    const EmittedModule module = emit_nlp_module(nlp);
    const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();

    if (!emit_dir.empty()) {
      for (const EmittedFile* f : {&module.header, &module.source}) std::ofstream(emit_dir + "/" + f->name) << f->text;
    }
    const LoadedCModule loaded({abi_header(), module.header, module.source});
    const auto& d = *loaded.function<const rumex_nlp*>(nlp.name() + "_nlp");
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<double> x(d.n), p(d.np), lam(d.m), jac(d.nnz_jac_g), hess(d.nnz_hess_l), work(d.work_size);
    for (double& v : x) v = uniform(rng);
    for (double& v : p) v = uniform(rng);
    for (double& v : lam) v = uniform(rng);
    const double sigma = 1.0;
    const double jac_us = time_call([&] { d.jac_g(x.data(), p.data(), jac.data(), work.data()); });
    const double hess_us = time_call([&] { d.hess_l(x.data(), p.data(), &sigma, lam.data(), hess.data(), work.data()); });

    std::cout << fmt::format("| {} | {} | {} | {} | {} | {:.1f} | {} | {} | {:.2f} | {:.2f} |\n", horizon, d.n, d.m,
                             d.nnz_jac_g, d.nnz_hess_l, build_ms, module.lines_of_code, d.work_size, jac_us, hess_us);
    json += fmt::format(
        "{}{{\"N\": {}, \"n\": {}, \"m\": {}, \"nnz_jac_g\": {}, \"nnz_hess_l\": {}, \"build_ms\": {:.3f}, "
        "\"c_lines\": {}, \"work_size\": {}, \"jac_g_us\": {:.3f}, \"hess_l_us\": {:.3f}}}",
        horizon == 10 ? "" : ", ", horizon, d.n, d.m, d.nnz_jac_g, d.nnz_hess_l, build_ms, module.lines_of_code,
        d.work_size, jac_us, hess_us);
  }
  json += "]\n";
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << json;
    if (!out) {
      std::cerr << "generator_bench: cannot write " << json_path << "\n";
      return 1;
    }
  }
  return 0;
}
