// NMPC benchmark: the closed loop over the ten-weed test tour with the
// generated unicycle OCP and Ipopt: per-step solve times and iterations, the
// share of time in generated code, per-iteration cost by linear solver, and
// the 2-core runs.
//
//   nmpc_bench [--model NAME] [--json FILE] [--cpu K] [--linear-solver suitesparse|mumps|both]
//              [--processes 2 | --threads 2] [--ipopt-clock wallclock|stock]
//              [--warm-mu X] [--primal-warm-start] [--ipopt NAME=VALUE]... [--budget S]
//              [--tour tour.csv [--radius M]] [--step-log FILE] [--cost brake-late|paper]
//              [--realtime]
//
// --tour drives the stops of a tour.csv (as `rumex plan` writes it) instead
// of the ten-weed tour, from its first stop, with Dubins segments of --radius
// (0.55 m). With --budget, the deadline figures: the wall time of every
// whole control step (estimate to input, solve or not), its p99 and p100, the
// steps longer than the budget plus 0.5 ms, and then the machine's own
// stalls: the longest gap between two clock reads of an empty loop on the
// same core for as long as the run took (a virtual machine is descheduled
// now and then; no controller can meet a deadline through that). The core is
// kept busy for a second before a budgeted run.
// --step-log writes every step of the (last) run as CSV: where the longest
// steps are, by segment, phase, status, iterations and the follower's events,
// and what the system did to the thread in each (CPU time, page faults,
// preemptions: a late step with little CPU time waited for the core).
// --realtime runs each control step as a robot's control thread runs: at
// SCHED_FIFO (no ordinary task preempts it; on the 2-core VM such preemptions
// of ~6 ms were the late steps that remained), its memory locked, one step
// per period of twice the budget (time compressed: the plant does not wait
// for 0.1 s). Between steps the thread is an ordinary one again and spins to
// the next period: the other tasks get the core then, the kernel's throttle
// of real-time threads (95 % of each second) never applies, and the core
// stays busy (a core left idle between steps ran them 20-100 % slower per
// iteration). Needs root or CAP_SYS_NICE.
// --cost paper drives the paper's cost (no distance pull) instead of the
// module's default (issue 17).
// --linear-solver both runs MUMPS and ours one after the other in this
// process, so that they are compared on the same machine state.
// --processes 2: two processes, one per core, each its own tour (the only
// safe way with MUMPS). --threads 2: two controllers on two threads of this
// process (ours only), results compared bit for bit with a one-thread run.
#include <fmt/format.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "../tests/support/fixed_tour.hpp"
#include "rumex/mission/metrics.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "rumex/modules/registry.hpp"

using namespace rumex;
using mission::percentile;

namespace {

constexpr const char* kUsage =
    "usage: nmpc_bench [--model NAME] [--json FILE] [--cpu K] [--linear-solver suitesparse|mumps|both]\n"
    "                  [--processes 2 | --threads 2] [--ipopt-clock wallclock|stock]\n"
    "                  [--warm-mu X] [--primal-warm-start] [--ipopt NAME=VALUE]... [--budget S]\n"
    "                  [--tour tour.csv [--radius M]] [--step-log FILE] [--cost brake-late|paper]\n"
    "                  [--realtime]\n"
    "The closed loop over the ten-weed test tour (or --tour's stops) with a generated OCP (--model, of\n"
    "this build's modules; default unicycle, the paper's):\n"
    "per-step solve times, iterations, the share in generated code and in the linear solver. With\n"
    "--budget, the deadline figures (every control step's wall time, the steps later than the budget\n"
    "plus 0.5 ms, and the machine's own stalls measured after the run). Prints one JSON object.\n";

struct Options {
  const rumex_nlp* model = rumex::modules::find("unicycle");
  std::string json_path;
  std::vector<dubins::Path> tour = test::fixed_tour();
  int cpu = -1;
  int processes = 1;
  int threads = 1;
  std::vector<std::string> linear_solvers{nlp::kSuiteSparseLinearSolver};
  nmpc::NmpcSettings settings;
  nmpc::Tuning tuning;  // empty: the module's default cost
  std::string step_log_path;
  bool realtime = false;
};

// --ipopt NAME=VALUE: Ipopt types its options, so a whole integer goes in as
// an integer, another number as a number, anything else as a string.
void set_ipopt_option(nlp::IpoptOptions& options, const std::string& name, const std::string& value) {
  std::size_t used = 0;
  try {
    const int whole = std::stoi(value, &used);
    if (used == value.size()) {
      options.integer_options[name] = whole;
      return;
    }
    const double number = std::stod(value, &used);
    if (used == value.size()) {
      options.numeric_options[name] = number;
      return;
    }
  } catch (const std::exception&) {
  }
  options.string_options[name] = value;
}

void pin_to(int cpu) {
  if (cpu < 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) std::perror("nmpc_bench: sched_setaffinity");
}

// On: SCHED_FIFO for the calling thread and every page of the process locked
// in memory, as a robot's control thread runs; throws when the system
// refuses. Off: back to an ordinary thread.
void set_realtime(bool on) {
  sched_param priority{};
  priority.sched_priority = on ? 50 : 0;
  if (sched_setscheduler(0, on ? SCHED_FIFO : SCHED_OTHER, &priority) != 0)
    throw std::runtime_error("--realtime: SCHED_FIFO refused (needs root or CAP_SYS_NICE)");
}

// Spins until the next multiple of `period_s` since `start`: the step
// period of a --realtime run.
void wait_for_next_period(std::chrono::steady_clock::time_point start, double period_s, long& period_index) {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(period_s));
  const auto now = std::chrono::steady_clock::now();
  do ++period_index; while (start + period * period_index <= now);  // a late step skips to the next slot
  while (std::chrono::steady_clock::now() < start + period * period_index) {
  }
}

struct Run {
  std::string json;                  // the summary
  std::vector<double> applied;       // every applied input, in order, to compare runs
  double wall_s = 0.0;
};

// The stops of a tour.csv (index,x,y,heading), joined by Dubins segments.
std::vector<dubins::Path> read_tour(const std::string& path, double radius_m) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<dubins::Pose> stops;
  while (std::getline(in, line)) {
    double index, x, y, heading;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &index, &x, &y, &heading) != 4)
      throw std::invalid_argument(path + ": not index,x,y,heading: " + line.substr(0, 40));
    stops.push_back({x, y, heading});
  }
  if (stops.size() < 2) throw std::invalid_argument(path + ": fewer than two stops");
  std::vector<dubins::Path> tour;
  for (std::size_t i = 1; i < stops.size(); ++i) tour.push_back(dubins::shortest_path(stops[i - 1], stops[i], radius_m));
  return tour;
}

const char* phase_name(nmpc::Phase phase) {
  switch (phase) {
    case nmpc::Phase::kDriving: return "driving";
    case nmpc::Phase::kStopping: return "stopping";
    case nmpc::Phase::kDwelling: return "dwelling";
    case nmpc::Phase::kDone: return "done";
  }
  return "";
}

// What the operating system did to the control thread during one step: the
// CPU time it got and the page faults and preemptions it met. A step whose
// wall time is far above its CPU time waited for the core; one with page
// faults touched memory for the first time.
struct ThreadUsage {
  double cpu_s = 0.0;
  long minor_faults = 0, major_faults = 0, involuntary_switches = 0;

  static ThreadUsage now() {
    ThreadUsage u;
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    u.cpu_s = static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    rusage r{};
    getrusage(RUSAGE_THREAD, &r);
    u.minor_faults = r.ru_minflt;
    u.major_faults = r.ru_majflt;
    u.involuntary_switches = r.ru_nivcsw;
    return u;
  }
  ThreadUsage operator-(const ThreadUsage& o) const {
    return {cpu_s - o.cpu_s, minor_faults - o.minor_faults, major_faults - o.major_faults,
            involuntary_switches - o.involuntary_switches};
  }
};

void write_step_log(const std::string& path, const sim::SimulationResult& r, const std::vector<ThreadUsage>& usage) {
  std::ofstream out(path);
  out << "t_s,step_ms,solve_ms,iterations,restoration_iterations,status,fallback,event,segment,phase,s,"
         "thread_cpu_ms,minor_faults,major_faults,involuntary_switches\n";
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    const auto& row = r.log[k];
    const ThreadUsage u = k < usage.size() ? usage[k] : ThreadUsage{};
    out << fmt::format("{:.2f},{:.3f},{:.3f},{},{},{},{},{},{},{},{:.6f},{:.3f},{},{},{}\n", row.t_s,
                       row.step_time_s * 1e3, row.solve_time_s * 1e3, row.iterations, row.restoration_iterations,
                       row.status, row.fallback ? 1 : 0, nmpc::to_string(row.event), row.segment,
                       phase_name(row.phase), row.s, u.cpu_s * 1e3, u.minor_faults, u.major_faults,
                       u.involuntary_switches);
  }
  if (!out) throw std::runtime_error(path + ": cannot write the step log");
}

Run run_tour(const rumex_nlp& model, nmpc::NmpcSettings settings, const nmpc::Tuning& tuning,
             const std::string& linear_solver, const std::vector<dubins::Path>& tour,
             const std::string& step_log_path = {}, bool paced = false) {
  settings.ipopt.linear_solver = linear_solver;
  nmpc::NmpcController controller(model, settings);
  controller.set_tuning(tuning);
  const auto start = std::chrono::steady_clock::now();
  sim::SimulationSettings sim_settings;
  sim_settings.max_time_s = 36000.0;
  std::vector<ThreadUsage> usage;  // per step, with --step-log
  ThreadUsage before;
  long period_index = 0;
  const bool log_steps = !step_log_path.empty();
  if (log_steps || paced)
    sim_settings.before_step = [&](std::span<const double>) {
      if (paced) set_realtime(true);
      if (log_steps) before = ThreadUsage::now();
    };
  if (log_steps || paced)
    sim_settings.after_step = [&](const sim::LogRow&, int) {
      if (log_steps) usage.push_back(ThreadUsage::now() - before);
      if (paced) {
        set_realtime(false);
        wait_for_next_period(start, 2.0 * settings.time_budget_s, period_index);
      }
    };
  // At rest on the first stop: the pose, then the model's other states at 0.
  std::vector<double> initial(static_cast<std::size_t>(controller.layout().nx), 0.0);
  initial[0] = tour[0].start.x_m;
  initial[1] = tour[0].start.y_m;
  initial[2] = tour[0].start.heading_rad;
  const auto r = sim::simulate(controller, tour, initial, sim_settings);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!step_log_path.empty()) write_step_log(step_log_path, r, usage);

  Run run;
  std::vector<double> ms, iterations, step_ms;
  double solve_s = 0.0, eval_s = 0.0, linear_s = 0.0, total_iterations = 0.0;
  int overruns = 0;
  for (const auto& row : r.log) {
    run.applied.insert(run.applied.end(), row.input.begin(), row.input.end());
    step_ms.push_back(row.step_time_s * 1e3);
    if (row.iterations == 0 && row.solve_time_s == 0.0) continue;  // the final, idle sample
    ms.push_back(row.solve_time_s * 1e3);
    iterations.push_back(row.iterations);
    total_iterations += row.iterations;
    solve_s += row.solve_time_s;
    eval_s += row.eval_time_s;
    linear_s += row.linear_solver_time_s;
    overruns += row.status == "User_Requested_Stop";
  }
  const double late_ms = settings.time_budget_s * 1e3 + 0.5;
  const auto late = std::count_if(step_ms.begin(), step_ms.end(), [&](double t) { return t > late_ms; });
  double max_error = 0.0;
  int treated = 0;
  for (const auto& v : r.visits) {
    max_error = std::max(max_error, v.final_error_m);
    treated += !v.missed && v.final_error_m <= 0.05;
  }
  run.json = fmt::format(
      "{{\"model\": \"{}\", \"linear_solver\": \"{}\", \"ipopt_clock\": \"{}\", \"steps\": {}, \"min_ms\": {:.3f}, "
      "\"median_ms\": {:.3f}, \"p95_ms\": {:.3f}, \"p99_ms\": {:.3f}, \"max_ms\": {:.3f}, "
      "\"iterations_median\": {}, \"iterations_total\": {}, \"per_iteration_ms\": {:.4f}, \"eval_share\": {:.4f}, "
      "\"linear_solver_share\": {:.4f}, \"failures\": {}, \"not_applied\": {}, "
      "\"budget_overruns\": {}, \"weeds_reached\": {}, \"weeds_total\": {}, \"max_final_error_m\": {:.4f}, "
      "\"budget_s\": {}, \"step_p99_ms\": {:.3f}, \"step_max_ms\": {:.3f}, \"steps_over_budget_plus_0_5ms\": {}, "
      "\"samples\": {}, \"wall_s\": {:.3f}}}",
      model.name, linear_solver, settings.ipopt.clock == nlp::IpoptClock::kStock ? "stock" : "wallclock", ms.size(),
      percentile(ms, 0.0), percentile(ms, 0.5), percentile(ms, 0.95), percentile(ms, 0.99), percentile(ms, 1.0),
      percentile(iterations, 0.5), total_iterations, solve_s * 1e3 / total_iterations, eval_s / solve_s,
      linear_solver == "mumps" ? -1.0 : linear_s / solve_s, r.trouble.solves_failed, r.solver_failures, overruns,
      treated, r.weeds_total, max_error, settings.time_budget_s, percentile(step_ms, 0.99),
      percentile(step_ms, 1.0), settings.time_budget_s > 0.0 ? late : 0, step_ms.size(), wall_s);
  run.wall_s = wall_s;
  return run;
}

// The longest gap (ms) between two reads of the clock in an empty loop of
// `seconds`, and how many gaps exceeded 0.5 ms: what the machine itself
// takes from a thread that never waits.
std::string machine_stalls(double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  double longest_s = 0.0;
  int over_half_ms = 0;
  while (std::chrono::duration<double>(last - start).count() < seconds) {
    const auto now = Clock::now();
    const double gap_s = std::chrono::duration<double>(now - last).count();
    longest_s = std::max(longest_s, gap_s);
    over_half_ms += gap_s > 0.5e-3;
    last = now;
  }
  return fmt::format("\"machine_probe_s\": {:.1f}, \"machine_max_stall_ms\": {:.3f}, \"machine_stalls_over_0_5ms\": {}",
                     seconds, longest_s * 1e3, over_half_ms);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Two processes, one per core, each its own tour.
std::string two_processes(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> files;
  std::vector<pid_t> children;
  for (int p = 0; p < 2; ++p) {
    files.push_back(fmt::format("/tmp/nmpc_bench_{}_{}.json", getpid(), p));
    const pid_t pid = fork();
    if (pid == 0) {
      pin_to(p);
      std::ofstream(files.back()) << run_tour(*o.model, o.settings, o.tuning, o.linear_solvers.front(), o.tour).json;
      _exit(0);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) waitpid(pid, nullptr, 0);
  std::string json = fmt::format("{{\"processes\": 2, \"wall_s\": {:.3f}, \"runs\": [", seconds_since(start));
  for (std::size_t p = 0; p < files.size(); ++p) {
    std::ifstream in(files[p]);
    json += (p ? ", " : "") + std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(files[p].c_str());
  }
  return json + "]}";
}

// One thread alone, then two threads at once; the threads' applied inputs
// must equal the lone run's bit for bit.
std::string two_threads(const Options& o) {
  const std::string& solver = o.linear_solvers.front();
  auto start = std::chrono::steady_clock::now();
  const Run alone = run_tour(*o.model, o.settings, o.tuning, solver, o.tour);
  const double alone_s = seconds_since(start);

  std::vector<Run> runs(2);
  start = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < 2; ++t)
    workers.emplace_back([&, t] {
      pin_to(t);
      runs[t] = run_tour(*o.model, o.settings, o.tuning, solver, o.tour);
    });
  for (auto& w : workers) w.join();
  const double both_s = seconds_since(start);
  const bool identical = runs[0].applied == alone.applied && runs[1].applied == alone.applied;
  return fmt::format(
      "{{\"threads\": 2, \"one_thread_wall_s\": {:.3f}, \"two_threads_wall_s\": {:.3f}, \"throughput_ratio\": {:.3f}, "
      "\"identical_to_one_thread\": {}, \"one_thread\": {}, \"runs\": [{}, {}]}}",
      alone_s, both_s, 2.0 * alone_s / both_s, identical ? "true" : "false", alone.json, runs[0].json, runs[1].json);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.settings.time_budget_s = 0.0;  // measure whole solves unless --budget says otherwise
  std::string tour_path;
  double radius_m = test::kTourRadius;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 == argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    try {
      if (arg == "--help" || arg == "-h") {
        std::cout << kUsage;
        return 0;
      }
      if (arg == "--model") {
        const std::string name = value();
        o.model = modules::find(name);
        if (!o.model) {
          std::string names;
          for (const auto& m : modules::all()) names += std::string(names.empty() ? "" : ", ") + m.name;
          throw std::invalid_argument("no module named '" + name + "' in this build (" + names + ")");
        }
      } else if (arg == "--json") o.json_path = value();
      else if (arg == "--cpu") o.cpu = std::stoi(value());
      else if (arg == "--processes") o.processes = std::stoi(value());
      else if (arg == "--threads") o.threads = std::stoi(value());
      else if (arg == "--linear-solver") {
        const std::string v = value();
        if (v == "both") o.linear_solvers = {"mumps", nlp::kSuiteSparseLinearSolver};
        else if (v == "mumps" || v == nlp::kSuiteSparseLinearSolver) o.linear_solvers = {v};
        else throw std::invalid_argument("--linear-solver is suitesparse, mumps or both");
      } else if (arg == "--ipopt-clock") {
        const std::string v = value();
        if (v != "stock" && v != "wallclock") throw std::invalid_argument("--ipopt-clock is wallclock or stock");
        o.settings.ipopt.clock = v == "stock" ? nlp::IpoptClock::kStock : nlp::IpoptClock::kWallclock;
      } else if (arg == "--warm-mu") o.settings.warm_start_mu_init = std::stod(value());
      else if (arg == "--primal-warm-start") o.settings.warm_start_duals = false;
      else if (arg == "--budget") o.settings.time_budget_s = std::stod(value());
      else if (arg == "--tour") tour_path = value();
      else if (arg == "--step-log") o.step_log_path = value();
      else if (arg == "--realtime") o.realtime = true;
      else if (arg == "--cost") {
        const std::string v = value();
        if (v == "paper") o.tuning = nmpc::Tuning::paper_cost();
        else if (v != "brake-late") throw std::invalid_argument("--cost is brake-late or paper");
      }
      else if (arg == "--radius") radius_m = std::stod(value());
      else if (arg == "--ipopt") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("--ipopt takes NAME=VALUE");
        set_ipopt_option(o.settings.ipopt, kv.substr(0, eq), kv.substr(eq + 1));
      } else throw std::invalid_argument("unknown option " + arg);
    } catch (const std::exception& e) {
      std::cerr << "nmpc_bench: " << e.what() << "\n";
      return 2;
    }
  }
  try {
    if (!tour_path.empty()) o.tour = read_tour(tour_path, radius_m);
  } catch (const std::exception& e) {
    std::cerr << "nmpc_bench: " << e.what() << "\n";
    return 2;
  }
  const bool parallel = o.processes == 2 || o.threads == 2;
  if (o.realtime && (parallel || !(o.settings.time_budget_s > 0.0))) {
    std::cerr << "nmpc_bench: --realtime paces a single run's steps by its --budget\n";
    return 2;
  }
  if (o.processes < 1 || o.processes > 2 || o.threads < 1 || o.threads > 2 || (o.processes == 2 && o.threads == 2)) {
    std::cerr << "nmpc_bench: --processes 2 or --threads 2, not both\n";
    return 2;
  }
  if (parallel && o.linear_solvers.size() != 1) {
    std::cerr << "nmpc_bench: the 2-core runs take one linear solver\n";
    return 2;
  }
  if (o.threads == 2 && o.linear_solvers.front() == "mumps") {
    std::cerr << "nmpc_bench: MUMPS in Ipopt 3.11 is not safe on two threads; use --processes 2\n";
    return 2;
  }

  try {  // a module that is no optimal-control problem is refused by the controller
    (void)nmpc::resolve_layout(*o.model);
  } catch (const std::exception& e) {
    std::cerr << "nmpc_bench: " << e.what() << "\n";
    return 2;
  }
  std::string json;
  if (o.processes == 2) {
    json = two_processes(o);
  } else if (o.threads == 2) {
    json = two_threads(o);
  } else {
    pin_to(o.cpu < 0 ? 0 : o.cpu);
    for (std::size_t k = 0; k < o.linear_solvers.size(); ++k) {
      // A core just out of idle ran the first 0.3 s of a run's steps up to
      // 5 ms late on the 2-core VM, whatever ran on it (a warm-up tour of one
      // segment did not help, one of five segments, 0.3 s, did, as does a
      // busy second): a robot's computer that runs its loop is not idle when
      // the mission starts.
      if (o.settings.time_budget_s > 0.0) machine_stalls(1.0);
      try {
        if (o.realtime) {  // refused here, before the run, rather than inside it
          set_realtime(true);
          set_realtime(false);
          if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) throw std::runtime_error("--realtime: mlockall refused");
        }
      } catch (const std::exception& e) {
        std::cerr << "nmpc_bench: " << e.what() << "\n";
        return 2;
      }
      Run run = run_tour(*o.model, o.settings, o.tuning, o.linear_solvers[k], o.tour, o.step_log_path, o.realtime);
      if (o.settings.time_budget_s > 0.0) run.json.insert(run.json.size() - 1, ", " + machine_stalls(run.wall_s));
      json += (k ? ",\n " : "") + run.json;
    }
    if (o.linear_solvers.size() > 1) json = "[" + json + "]";
  }
  std::cout << json << "\n";
  if (!o.json_path.empty()) std::ofstream(o.json_path) << json << "\n";
  return 0;
}
