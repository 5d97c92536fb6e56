// Planner scale benchmark (issue 15): `rumex plan` end to end on fields of
// thousands of weeds, as a user runs it, with its wall time from start to
// written files, its peak memory, the per-phase seconds of its plan.json,
// and the simple baseline "Euclidean order + best headings by DP".
//
//   plan_scale_bench --rumex build/runtime/rumex [--limits 20] [--fields hectare:5000,hectare:10000,square50:10000]
//                    [--headings 10] [--radius 0.55] [--folder DIR] [--json FILE]
//
// A field is KIND:N, uniform random weeds (seed 2026): hectare on 100 m x
// 100 m, square50 on 50 m x 50 m, paper at the paper's density (150 weeds
// on 20 m x 60 m, scaled). Each field is planned once per limit.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "list_arguments.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex;

namespace {

struct Field {
  std::string kind;
  int weeds = 0;
};

std::vector<dtsp::Weed> make_field(const Field& f) {
  constexpr std::uint64_t kSeed = 2026;
  if (f.kind == "hectare") return dtsp::uniform_field(f.weeds, 100.0, 100.0, kSeed);
  if (f.kind == "square50") return dtsp::uniform_field(f.weeds, 50.0, 50.0, kSeed);
  if (f.kind == "paper") return dtsp::uniform_field_at_paper_density(f.weeds, kSeed);
  throw std::invalid_argument("plan_scale_bench: unknown field kind '" + f.kind + "' (hectare, square50, paper)");
}

void write_csv(const std::filesystem::path& path, const std::vector<dtsp::Weed>& weeds) {
  std::ofstream out(path);
  out << "x,y\n";
  for (const dtsp::Weed& w : weeds) out << fmt::format("{:.17g},{:.17g}\n", w.x_m, w.y_m);
  if (!out) throw std::runtime_error("plan_scale_bench: cannot write " + path.string());
}

struct Run {
  double wall_s = 0.0;
  double peak_mib = 0.0;
  int exit_code = -1;
};

// The command as a child process: its wall time and its own peak memory.
Run run(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("plan_scale_bench: fork failed");
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = open("/dev/null", O_WRONLY);  // (the summary; errors stay on stderr)
    dup2(null, STDOUT_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string rumex_path = "build/runtime/rumex", json_path;
  std::vector<double> limits{20};
  std::vector<Field> fields{{"hectare", 5000}, {"hectare", 10000}, {"square50", 10000}};
  int headings = 10;
  double radius_m = 0.55;
  std::filesystem::path folder = std::filesystem::temp_directory_path() / "rumex_plan_scale";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      const std::string value = argv[++i];
      if (arg == "--rumex") rumex_path = value;
      else if (arg == "--limits") limits = bench::parse_numbers<double>(value);
      else if (arg == "--headings") headings = std::stoi(value);
      else if (arg == "--radius") radius_m = std::stod(value);
      else if (arg == "--folder") folder = value;
      else if (arg == "--json") json_path = value;
      else if (arg == "--fields") {
        fields.clear();
        for (const std::string& item : bench::split_words(value)) {
          const auto colon = item.find(':');
          if (colon == std::string::npos) throw std::invalid_argument("--fields takes KIND:N,...");
          fields.push_back({item.substr(0, colon), std::stoi(item.substr(colon + 1))});
        }
      } else {
        throw std::invalid_argument("unknown option " + arg);
      }
    }
    if (!std::filesystem::exists(rumex_path)) throw std::invalid_argument("no rumex at " + rumex_path + " (--rumex)");
  } catch (const std::exception& e) {
    std::cerr << "plan_scale_bench: " << e.what() << "\n";
    return 2;
  }
  std::filesystem::create_directories(folder);

  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  std::string phase_table;
  std::cout << "| field | weeds | limit s | wall s | wall / limit | peak MiB | coupled m | Euclid order + DP m | "
               "coupled / (order + DP) | refined from | bound m | exit |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Field& f : fields) {
    const std::vector<dtsp::Weed> weeds = make_field(f);
    const std::string name = fmt::format("{}_{}", f.kind, f.weeds);
    const std::filesystem::path csv = folder / (name + ".csv");
    write_csv(csv, weeds);
    // The simple baseline, once per field: the Euclidean tour's order with
    // the best K headings for it.
    const dtsp::EuclideanTour euclid = dtsp::euclidean_tour(weeds);
    dtsp::Plan euclid_order;
    euclid_order.order = euclid.order;
    euclid_order.headings_rad.assign(euclid.order.size(), 0.0);
    const dtsp::Plan order_dp = dtsp::refine_headings(weeds, euclid_order, headings, radius_m);
    for (double limit : limits) {
      const std::filesystem::path out = folder / fmt::format("{}_limit{:g}", name, limit);
      const Run r = run({rumex_path, "plan", csv.string(), "--time-limit", fmt::format("{:g}", limit), "--headings",
                         std::to_string(headings), "--radius", fmt::format("{:g}", radius_m), "--out", out.string(),
                         "--quiet"});
      nlohmann::ordered_json plan;
      if (r.exit_code == 0) plan = nlohmann::ordered_json::parse(std::ifstream(out / "plan.json"));
      const double length = r.exit_code == 0 ? plan["length_m"].get<double>() : 0.0;
      std::cout << fmt::format("| {} | {} | {:g} | {:.2f} | {:.3f} | {:.0f} | {:.2f} | {:.2f} | {:.3f} | {} | {:.2f} | {} |\n",
                               f.kind, f.weeds, limit, r.wall_s, r.wall_s / limit, r.peak_mib, length,
                               order_dp.length_m, length / order_dp.length_m,
                               r.exit_code == 0 ? plan["refine_headings"].get<int>() : 0,
                               r.exit_code == 0 ? plan["lower_bound_m"].get<double>() : 0.0, r.exit_code)
                << std::flush;
      nlohmann::ordered_json row{{"field", f.kind}, {"weeds", f.weeds}, {"limit_s", limit}, {"wall_s", r.wall_s},
                                 {"peak_mib", r.peak_mib}, {"coupled_m", length}, {"order_dp_m", order_dp.length_m},
                                 {"exit", r.exit_code}};
      if (r.exit_code == 0) {
        row["phase_seconds"] = plan["phase_seconds"];
        std::string cells;
        for (const auto& phase : plan["phase_seconds"])
          cells += fmt::format("{} {:.2f}, ", phase["phase"].get<std::string>(), phase["seconds"].get<double>());
        phase_table += fmt::format("| {} {} | {:g} | {} |\n", f.kind, f.weeds, limit, cells.substr(0, cells.size() - 2));
      }
      results.push_back(row);
    }
  }
  std::cout << "\n| field | limit s | seconds per phase (plan.json) |\n|---|---|---|\n" << phase_table;
  if (!json_path.empty()) std::ofstream(json_path) << results.dump(2) << "\n";
  return 0;
}
