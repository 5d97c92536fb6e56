// DTSP benchmark: lower bound, Euclidean tour, decoupled, coupled lengths and
// wall time over synthetic fields (uniform, and clustered as real weeds grow
// in patches), turning radii and heading counts.
//
//   dtsp_bench [--json FILE] [--sizes 50,150] [--headings 4,8,10,16] [--fields uniform,clustered]
//              [--radii 0.5,1] [--rounds R] [--removal-rounds R] [--time-limit S]
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "list_arguments.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex::dtsp;
using rumex::bench::parse_numbers;
using rumex::bench::split_words;

namespace {

// Peak resident memory of the process so far (the planner's matrices dominate).
double peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  std::vector<int> sizes{50, 150}, headings{4, 8, 10, 16};
  int rounds = PlanOptions{}.rounds, removal_rounds = -1;
  std::vector<std::string> kinds{"uniform", "clustered"};
  std::vector<double> radii{0.5, 1.0};
  double time_limit_s = 1e9;  // rounds decide, unless a limit is given
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) { std::cerr << "dtsp_bench: " << arg << " needs a value\n"; return 2; }
    if (arg == "--json") json_path = argv[++i];
    else if (arg == "--sizes") sizes = parse_numbers<int>(argv[++i]);
    else if (arg == "--headings") headings = parse_numbers<int>(argv[++i]);
    else if (arg == "--rounds") rounds = std::stoi(argv[++i]);
    else if (arg == "--removal-rounds") removal_rounds = std::stoi(argv[++i]);
    else if (arg == "--fields") kinds = split_words(argv[++i]);
    else if (arg == "--radii") radii = parse_numbers<double>(argv[++i]);
    else if (arg == "--time-limit") time_limit_s = std::stod(argv[++i]);
    else { std::cerr << "dtsp_bench: unknown option " << arg << "\n"; return 2; }
  }
  std::cout << "| field | n | rho m | K | bound m | Euclidean m | decoupled m | coupled m | coupled / Euclid | decoupled / Euclid | coupled / bound | coupled s | refined m | refined / Euclid | refine s | Euclid order + DP m | coupled / (order + DP) | peak MiB |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string json = "[";
  bool first = true;
  for (const std::string& kind : kinds) {
    for (int n : sizes) {
      const auto w = kind == "uniform" ? uniform_field_at_paper_density(n, 2025) : clustered_field_at_paper_density(n, 2025);
      const double bound = held_karp_bound(w);
      const EuclideanTour euclid_tour = euclidean_tour(w);
      const double euclid = euclid_tour.length_m;
      for (double rho : radii) {
        for (int k : headings) {
          PlanOptions o;
          o.turning_radius_m = rho;
          o.headings = k;
          o.rounds = rounds;
          o.removal_rounds = removal_rounds;
          o.time_limit_s = time_limit_s;
          const auto t0 = std::chrono::steady_clock::now();
          const Plan coupled = plan_coupled(w, o);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const Plan decoupled = plan_decoupled(w, o);
          // The simple baseline: the Euclidean order, best K headings for it by DP.
          const Plan order_dp = refine_headings(
              w, Plan{euclid_tour.order, std::vector<double>(euclid_tour.order.size(), 0.0), 0.0}, k, rho);
          // Refinement on 80 headings: a multiple of every K above, so never longer.
          const auto t1 = std::chrono::steady_clock::now();
          const Plan refined = refine_headings(w, coupled, 80, rho);
          const double refine_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
          std::cout << fmt::format(
              "| {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {:.2f} | {:.3f} | {:.2f} | {:.2f} | {:.3f} | {:.0f} |\n",
              kind, n, rho, k, bound, euclid, decoupled.length_m, coupled.length_m, coupled.length_m / euclid,
              decoupled.length_m / euclid, coupled.length_m / bound, seconds, refined.length_m, refined.length_m / euclid,
              refine_s, order_dp.length_m, coupled.length_m / order_dp.length_m, peak_mib());
          json += fmt::format("{}{{\"field\": \"{}\", \"n\": {}, \"rho_m\": {}, \"K\": {}, \"lower_bound_m\": {:.4f}, "
                              "\"euclidean_tour_m\": {:.4f}, \"decoupled_m\": {:.4f}, \"coupled_m\": {:.4f}, \"coupled_s\": {:.3f}, "
                              "\"refined_m\": {:.4f}, \"euclid_order_dp_m\": {:.4f}, \"peak_mib\": {:.0f}}}",
                              first ? "" : ", ", kind, n, rho, k, bound, euclid, decoupled.length_m, coupled.length_m, seconds,
                              refined.length_m, order_dp.length_m, peak_mib());
          first = false;
        }
      }
    }
  }
  json += "]\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
}
