// The coupled search against the exact optimum (dtsp::plan_exact) on small
// seeded fields at the benchmark's density, and how much longer the simple
// baseline ("Euclidean order + best K headings by DP") and the decoupled plan
// are than that optimum: what any search can gain over them on such fields.
//
//   dtsp_exact_bench [--json FILE] [--sizes 12] [--headings 4,10,16] [--fields uniform,clustered]
//                    [--radii 0.5,1] [--seeds 10]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "list_arguments.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex::dtsp;
using rumex::bench::parse_numbers;
using rumex::bench::split_words;

namespace {

double seconds_of(auto&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  std::vector<int> sizes{12}, headings{4, 10, 16};
  std::vector<std::string> kinds{"uniform", "clustered"};
  std::vector<double> radii{0.5, 1.0};
  int seeds = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) { std::cerr << "dtsp_exact_bench: " << arg << " needs a value\n"; return 2; }
    if (arg == "--json") json_path = argv[++i];
    else if (arg == "--sizes") sizes = parse_numbers<int>(argv[++i]);
    else if (arg == "--headings") headings = parse_numbers<int>(argv[++i]);
    else if (arg == "--fields") kinds = split_words(argv[++i]);
    else if (arg == "--radii") radii = parse_numbers<double>(argv[++i]);
    else if (arg == "--seeds") seeds = std::stoi(argv[++i]);
    else { std::cerr << "dtsp_exact_bench: unknown option " << arg << "\n"; return 2; }
  }
  std::cout << "| field | n | rho m | K | seeds | coupled = optimum | coupled / optimum, worst | exact s, mean | coupled s, mean | "
               "(order + DP) / optimum, min / median / max | decoupled / optimum, median |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string json = "[";
  for (const std::string& kind : kinds)
    for (int n : sizes)
      for (double rho : radii)
        for (int k : headings) {
          int found = 0;
          double worst = 1.0, exact_s = 0.0, coupled_s = 0.0;
          std::vector<double> baseline_ratio, decoupled_ratio;
          for (int seed = 1; seed <= seeds; ++seed) {
            const auto w = kind == "uniform" ? uniform_field_at_paper_density(n, seed)
                                             : clustered_field_at_paper_density(n, seed);
            PlanOptions o;
            o.turning_radius_m = rho;
            o.headings = k;
            o.time_limit_s = 1e9;
            Plan exact, coupled;
            exact_s += seconds_of([&] { exact = plan_exact(w, o); });
            coupled_s += seconds_of([&] { coupled = plan_coupled(w, o); });
            const EuclideanTour euclid = euclidean_tour(w);
            const Plan order_dp =
                refine_headings(w, Plan{euclid.order, std::vector<double>(w.size(), 0.0), 0.0}, k, rho);
            found += coupled.length_m <= exact.length_m + 1e-9;
            worst = std::max(worst, coupled.length_m / exact.length_m);
            baseline_ratio.push_back(order_dp.length_m / exact.length_m);
            decoupled_ratio.push_back(plan_decoupled(w, o).length_m / exact.length_m);
          }
          const auto [low, high] = std::minmax_element(baseline_ratio.begin(), baseline_ratio.end());
          std::cout << fmt::format("| {} | {} | {} | {} | {} | {} | {:.5f} | {:.2f} | {:.2f} | {:.3f} / {:.3f} / {:.3f} | {:.3f} |\n",
                                   kind, n, rho, k, seeds, found, worst, exact_s / seeds, coupled_s / seeds, *low,
                                   median(baseline_ratio), *high, median(decoupled_ratio))
                    << std::flush;
          json += fmt::format("{}{{\"field\": \"{}\", \"n\": {}, \"rho_m\": {}, \"K\": {}, \"seeds\": {}, "
                              "\"coupled_optimal\": {}, \"coupled_over_optimum_worst\": {:.6f}, \"exact_s_mean\": {:.3f}, "
                              "\"coupled_s_mean\": {:.3f}, \"order_dp_over_optimum_min\": {:.4f}, "
                              "\"order_dp_over_optimum_median\": {:.4f}, \"order_dp_over_optimum_max\": {:.4f}, "
                              "\"decoupled_over_optimum_median\": {:.4f}}}",
                              json.size() > 1 ? ", " : "", kind, n, rho, k, seeds, found, worst, exact_s / seeds,
                              coupled_s / seeds, *low, median(baseline_ratio), *high, median(decoupled_ratio));
        }
  json += "]\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
}
