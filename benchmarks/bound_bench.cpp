// Lower bounds against plans: the Held-Karp bound (Euclidean) and the
// turning bound (dtsp::turning_bound, tours at the K candidate headings)
// beside the coupled plan at those headings, per field: how much of the gap
// between Held-Karp and the plan the turning bound closes. Then both bounds
// against the exact optimum on small seeded fields.
//
//   bound_bench [--json FILE] [--sizes 50,150,400] [--fields uniform,clustered,dense]
//               [--radii 0.5,1] [--headings 10,16] [--exact-size 12] [--exact-seeds 10]
//
// "dense" is 150 weeds (whatever --sizes) in patches of six on 10 m x 15 m,
// issue 15's dense clustered field; the others are dtsp_bench's fields (seed
// 2025). The exact rows are at K = 10 only (the exact table grows as 2^n n K
// and its steps as K^3): seeded fields of --exact-size weeds, the dense ones
// on 2 m x 3 m.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "list_arguments.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/dtsp/turning_bound.hpp"

using namespace rumex::dtsp;
using rumex::bench::parse_numbers;
using rumex::bench::split_words;

namespace {

std::vector<Weed> field_of(const std::string& kind, int n, std::uint64_t seed) {
  if (kind == "uniform") return uniform_field_at_paper_density(n, seed);
  if (kind == "clustered") return clustered_field_at_paper_density(n, seed);
  if (kind == "dense") return clustered_field(n, 10.0, 15.0, seed);
  throw std::invalid_argument("bound_bench: unknown field " + kind + " (uniform, clustered, dense)");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TurningBound turning_of(const std::vector<Weed>& w, double rho, int k, double held_karp_m, double tour_m) {
  TurningBoundOptions o;
  o.turning_radius_m = rho;
  o.headings_rad = candidate_headings(k);
  o.held_karp_m = held_karp_m;
  o.tour_length_m = tour_m;
  return turning_bound(w, o);
}

}  // namespace

int main(int argc, char** argv) try {
  std::string json_path;
  std::vector<int> sizes{50, 150, 400}, headings{10, 16};
  std::vector<std::string> kinds{"uniform", "clustered", "dense"};
  std::vector<double> radii{0.5, 1.0};
  int exact_size = 12, exact_seeds = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--json") json_path = value;
    else if (arg == "--sizes") sizes = parse_numbers<int>(value);
    else if (arg == "--headings") headings = parse_numbers<int>(value);
    else if (arg == "--fields") kinds = split_words(value);
    else if (arg == "--radii") radii = parse_numbers<double>(value);
    else if (arg == "--exact-size") exact_size = std::stoi(value);
    else if (arg == "--exact-seeds") exact_seeds = std::stoi(value);
    else throw std::invalid_argument("unknown option " + arg);
  }

  std::string json = "{\"plans\": [";
  std::cout << "| field | n | rho m | K | Held-Karp m | turning m | coupled m | coupled / Held-Karp | coupled / turning | "
               "gap closed | turning s |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool first = true;
  for (const std::string& kind : kinds)
    for (int n : kind == "dense" ? std::vector<int>{150} : sizes) {
      const std::vector<Weed> w = field_of(kind, n, 2025);
      const double held_karp = held_karp_bound(w);
      for (double rho : radii)
        for (int k : headings) {
          PlanOptions o;
          o.turning_radius_m = rho;
          o.headings = k;
          o.time_limit_s = 1e9;  // ended by its rounds, as dtsp_bench
          const Plan coupled = plan_coupled(w, o);
          const auto t0 = std::chrono::steady_clock::now();
          const TurningBound turning = turning_of(w, rho, k, held_karp, coupled.length_m);
          const double bound_s = seconds_since(t0);
          const double closed = (turning.length_m - held_karp) / (coupled.length_m - held_karp);
          std::cout << fmt::format("| {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.3f} | {:.3f} | {:.0f} % | {:.2f} |\n",
                                   kind, n, rho, k, held_karp, turning.length_m, coupled.length_m,
                                   coupled.length_m / held_karp, coupled.length_m / turning.length_m, 100 * closed,
                                   bound_s)
                    << std::flush;
          json += fmt::format("{}{{\"field\": \"{}\", \"n\": {}, \"rho_m\": {}, \"K\": {}, \"held_karp_m\": {:.4f}, "
                              "\"turning_bound_m\": {:.4f}, \"coupled_m\": {:.4f}, \"gap_closed\": {:.4f}, "
                              "\"turning_s\": {:.3f}}}",
                              first ? "" : ", ", kind, n, rho, k, held_karp, turning.length_m, coupled.length_m, closed,
                              bound_s);
          first = false;
        }
    }

  json += "], \"exact\": [";
  std::cout << "\n| field | n | rho m | K | seeds | Held-Karp / optimum, mean (min) | turning / optimum, mean (min, max) |\n"
               "|---|---|---|---|---|---|---|\n";
  first = true;
  for (const std::string& kind : kinds)
    for (double rho : radii) {
        const int k = 10;
        double hk_sum = 0, hk_min = 1e9, t_sum = 0, t_min = 1e9, t_max = 0;
        for (int seed = 1; seed <= exact_seeds; ++seed) {
          const std::vector<Weed> w = kind == "uniform"   ? uniform_field_at_paper_density(exact_size, seed)
                                      : kind == "dense"   ? clustered_field(exact_size, 2.0, 3.0, seed)
                                                          : clustered_field_at_paper_density(exact_size, seed);
          PlanOptions o;
          o.turning_radius_m = rho;
          o.headings = k;
          const double optimum = plan_exact(w, o).length_m;
          const double held_karp = held_karp_bound(w);
          const double turning = turning_of(w, rho, k, held_karp, optimum).length_m;
          hk_sum += held_karp / optimum, hk_min = std::min(hk_min, held_karp / optimum);
          t_sum += turning / optimum, t_min = std::min(t_min, turning / optimum), t_max = std::max(t_max, turning / optimum);
        }
        std::cout << fmt::format("| {} | {} | {} | {} | {} | {:.3f} ({:.3f}) | {:.3f} ({:.3f}, {:.3f}) |\n", kind, exact_size,
                                 rho, k, exact_seeds, hk_sum / exact_seeds, hk_min, t_sum / exact_seeds, t_min, t_max)
                  << std::flush;
        json += fmt::format("{}{{\"field\": \"{}\", \"n\": {}, \"rho_m\": {}, \"K\": {}, \"seeds\": {}, "
                            "\"held_karp_over_optimum_mean\": {:.4f}, \"turning_over_optimum_mean\": {:.4f}, "
                            "\"turning_over_optimum_max\": {:.4f}}}",
                            first ? "" : ", ", kind, exact_size, rho, k, exact_seeds, hk_sum / exact_seeds,
                            t_sum / exact_seeds, t_max);
        first = false;
      }
  json += "]}\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bound_bench: " << e.what() << "\n";
  return 2;
}
