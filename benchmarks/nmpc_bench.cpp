// NMPC benchmark: the closed loop over the ten-weed test tour with the
// generated unicycle OCP and Ipopt, per-step solve times and iterations, the
// share of time spent in generated code, and a 2-core run (two processes,
// each its own tour: Ipopt 3.11 with MUMPS is not safe in two threads).
//
//   nmpc_bench [--json FILE] [--cpu K] [--processes 1|2] [--warm-mu X]
//              [--primal-warm-start] [--ipopt NAME=VALUE]... [--budget S]
#include <fmt/format.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "../tests/support/fixed_tour.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

struct Options {
  std::string json_path;
  int cpu = -1;
  int processes = 1;
  nmpc::NmpcSettings settings;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void pin_to(int cpu) {
  if (cpu < 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) std::perror("nmpc_bench: sched_setaffinity");
}

// One closed-loop run; the summary as JSON.
std::string run_tour(const Options& o) {
  nmpc::NmpcController controller(unicycle_nlp, o.settings);
  const auto start = std::chrono::steady_clock::now();
  const auto r = sim::simulate(controller, test::fixed_tour(), {0.0, 0.0, 0.0});
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<double> ms, iterations;
  double solve_s = 0.0, eval_s = 0.0;
  int overruns = 0;
  for (const auto& row : r.log) {
    if (row.iterations == 0 && row.solve_time_s == 0.0) continue;  // the final, idle sample
    ms.push_back(row.solve_time_s * 1e3);
    iterations.push_back(row.iterations);
    solve_s += row.solve_time_s;
    eval_s += row.eval_time_s;
    overruns += row.status == "User_Requested_Stop";
  }
  double max_error = 0.0;
  for (const auto& v : r.visits) max_error = std::max(max_error, v.final_error_m);
  const double total_iterations = [&] { double t = 0; for (double i : iterations) t += i; return t; }();
  return fmt::format(
      "{{\"steps\": {}, \"min_ms\": {:.3f}, \"median_ms\": {:.3f}, \"p95_ms\": {:.3f}, \"p99_ms\": {:.3f}, "
      "\"max_ms\": {:.3f}, \"iterations_median\": {}, \"per_iteration_ms\": {:.4f}, \"eval_share\": {:.4f}, "
      "\"failures\": {}, \"budget_overruns\": {}, \"weeds_reached\": {}, \"weeds_total\": {}, "
      "\"max_final_error_m\": {:.4f}, \"wall_s\": {:.3f}, \"linear_solver\": \"{}\"}}",
      ms.size(), percentile(ms, 0.0), percentile(ms, 0.5), percentile(ms, 0.95), percentile(ms, 0.99),
      percentile(ms, 1.0), percentile(iterations, 0.5), solve_s * 1e3 / total_iterations, eval_s / solve_s,
      r.solver_failures, overruns, r.visits.size(), r.weeds_total, max_error, wall_s, o.settings.ipopt.linear_solver);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.settings.time_budget_s = 0.0;  // measure whole solves unless --budget says otherwise
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 == argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    try {
      if (arg == "--json") o.json_path = value();
      else if (arg == "--cpu") o.cpu = std::stoi(value());
      else if (arg == "--processes") o.processes = std::stoi(value());
      else if (arg == "--warm-mu") o.settings.warm_start_mu_init = std::stod(value());
      else if (arg == "--primal-warm-start") o.settings.warm_start_duals = false;
      else if (arg == "--budget") o.settings.time_budget_s = std::stod(value());
      else if (arg == "--ipopt") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("--ipopt takes NAME=VALUE");
        o.settings.ipopt.string_options[kv.substr(0, eq)] = kv.substr(eq + 1);
      } else throw std::invalid_argument("unknown option " + arg);
    } catch (const std::exception& e) {
      std::cerr << "nmpc_bench: " << e.what() << "\n";
      return 2;
    }
  }
  if (o.processes < 1 || o.processes > 2) {
    std::cerr << "nmpc_bench: --processes is 1 or 2\n";
    return 2;
  }

  std::string json;
  if (o.processes == 1) {
    pin_to(o.cpu < 0 ? 0 : o.cpu);
    json = run_tour(o);
  } else {
    // Two processes, one per core, each its own tour; throughput is the steps
    // of both over the wall time until both are done.
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> files;
    std::vector<pid_t> children;
    for (int p = 0; p < 2; ++p) {
      files.push_back(fmt::format("/tmp/nmpc_bench_{}_{}.json", getpid(), p));
      const pid_t pid = fork();
      if (pid == 0) {
        pin_to(p);
        std::ofstream(files.back()) << run_tour(o);
        _exit(0);
      }
      children.push_back(pid);
    }
    for (pid_t pid : children) waitpid(pid, nullptr, 0);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    json = fmt::format("{{\"processes\": 2, \"wall_s\": {:.3f}, \"runs\": [", wall_s);
    for (std::size_t p = 0; p < files.size(); ++p) {
      std::ifstream in(files[p]);
      json += (p ? ", " : "") + std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::remove(files[p].c_str());
    }
    json += "]}";
  }
  std::cout << json << "\n";
  if (!o.json_path.empty()) std::ofstream(o.json_path) << json << "\n";
  return 0;
}
