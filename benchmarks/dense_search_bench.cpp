// The coupled search where it is weakest: dense clustered fields (patches of
// six weeds, most of them closer than 2 rho), at the default settings of
// `rumex plan` against the longest runs we can afford (several seeds, many
// times the rounds, a long time limit) and against the turning bound.
//
//   dense_search_bench [--json FILE] [--seeds 1,2,3] [--radii 0.5,1] [--headings 10,16]
//                      [--long-seeds 2] [--long-factor 5] [--long-limit 90] [--time-limit 20]
//                      [--population N]
//
// Fields: 150 weeds in patches on 10 m x 15 m (issue 15's dense clustered
// field), one per seed. "default" is plan_coupled with rumex plan's options
// (its rounds, --time-limit 20); "longest" the best of --long-seeds searches
// with --long-factor times the kick and remove-and-reinsert rounds each,
// each search given --long-limit seconds (the kicks stop after so many in a
// row without improvement, which on these fields can take minutes).
// --population sets PlanOptions::population for both (default: the
// planner's); the long runs get --long-factor times its generations too.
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

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) try {
  std::string json_path;
  std::vector<int> seeds{1, 2, 3}, headings{10, 16};
  std::vector<double> radii{0.5, 1.0};
  int long_seeds = 2, long_factor = 5;
  double time_limit_s = 20.0, long_limit_s = 90.0;
  int population = PlanOptions{}.population;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--json") json_path = value;
    else if (arg == "--seeds") seeds = parse_numbers<int>(value);
    else if (arg == "--radii") radii = parse_numbers<double>(value);
    else if (arg == "--headings") headings = parse_numbers<int>(value);
    else if (arg == "--long-seeds") long_seeds = std::stoi(value);
    else if (arg == "--long-factor") long_factor = std::stoi(value);
    else if (arg == "--time-limit") time_limit_s = std::stod(value);
    else if (arg == "--long-limit") long_limit_s = std::stod(value);
    else if (arg == "--population") population = std::stoi(value);
    else throw std::invalid_argument("unknown option " + arg);
  }
  std::cout << "| seed | rho m | K | default m | default s | longest m | longest s (all seeds) | default / longest | "
               "turning bound m | longest / bound |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::string json = "[";
  bool first = true;
  for (int seed : seeds) {
    const std::vector<Weed> weeds = clustered_field(150, 10.0, 15.0, static_cast<std::uint64_t>(seed));
    const double held_karp = held_karp_bound(weeds);
    for (double rho : radii)
      for (int k : headings) {
        PlanOptions o;
        o.turning_radius_m = rho;
        o.headings = k;
        o.time_limit_s = time_limit_s;
        o.population = population;
        auto t0 = std::chrono::steady_clock::now();
        const Plan plan = plan_coupled(weeds, o);
        const double default_s = seconds_since(t0);

        PlanOptions long_run = o;
        long_run.time_limit_s = long_limit_s;
        long_run.rounds = o.rounds * long_factor;
        long_run.generations = o.generations * long_factor;
        long_run.removal_rounds = std::max(100 * static_cast<int>(weeds.size()), 10000) * long_factor;  // the default, times the factor
        double longest = plan.length_m;
        t0 = std::chrono::steady_clock::now();
        for (int s = 0; s < long_seeds; ++s) {
          long_run.seed = 1000 + 2 * static_cast<std::uint64_t>(s);  // each search runs seeds s and s + 1
          longest = std::min(longest, plan_coupled(weeds, long_run).length_m);
        }
        const double longest_s = seconds_since(t0);
        TurningBoundOptions b;
        b.turning_radius_m = rho;
        b.headings_rad = candidate_headings(k);
        b.held_karp_m = held_karp;
        b.tour_length_m = longest;
        const double bound = turning_bound(weeds, b).length_m;
        std::cout << fmt::format("| {} | {} | {} | {:.2f} | {:.1f} | {:.2f} | {:.0f} | {:.4f} | {:.2f} | {:.3f} |\n", seed, rho,
                                 k, plan.length_m, default_s, longest, longest_s, plan.length_m / longest, bound,
                                 longest / bound)
                  << std::flush;
        json += fmt::format("{}{{\"seed\": {}, \"rho_m\": {}, \"K\": {}, \"default_m\": {:.4f}, \"default_s\": {:.3f}, "
                            "\"longest_m\": {:.4f}, \"longest_s\": {:.1f}, \"turning_bound_m\": {:.4f}}}",
                            first ? "" : ", ", seed, rho, k, plan.length_m, default_s, longest, longest_s, bound);
        first = false;
      }
  }
  json += "]\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
} catch (const std::exception& e) {
  std::cerr << "dense_search_bench: " << e.what() << "\n";
  return 2;
}
