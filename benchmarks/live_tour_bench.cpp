// What a weed found on the way costs the robot's loop: the wall time of
// dtsp::LiveTour::add_weed (cheapest place and heading, then the heading
// repair) on planned tours of the paper's density, and of remove_weed.
//
//   live_tour_bench [--sizes 150,2000] [--additions 500] [--json FILE]
//
// Each size: the coupled plan of a uniform field at the paper's density
// (seed 2025, ended by a 5 s limit at 2000 weeds: the tour's quality does
// not change what an insertion costs), then --additions weeds at seeded
// random places in the field's box added one after another, then as many
// of the tour's weeds removed.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "list_arguments.hpp"
#include "rumex/dtsp/live_tour.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/mission/metrics.hpp"

using namespace rumex::dtsp;
using rumex::bench::parse_numbers;
using rumex::mission::percentile;

int main(int argc, char** argv) try {
  std::vector<int> sizes{150, 2000};
  int additions = 500;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--sizes") sizes = parse_numbers<int>(value);
    else if (arg == "--additions") additions = std::stoi(value);
    else if (arg == "--json") json_path = value;
    else throw std::invalid_argument("unknown option " + arg);
  }
  if (additions < 1) throw std::invalid_argument("--additions must be >= 1");
  std::cout << "| weeds | additions | add median ms | add p99 ms | add max ms | remove median ms | remove p99 ms | "
               "tour m before | after additions |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string json = "[";
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    const int n = sizes[s];
    const std::vector<Weed> weeds = uniform_field_at_paper_density(n, 2025);
    PlanOptions o;
    o.turning_radius_m = 0.55;
    o.time_limit_s = 5.0;
    const Plan plan = plan_coupled(weeds, o);
    LiveTour live(weeds, plan);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Weed& w : weeds) x0 = std::min(x0, w.x_m), x1 = std::max(x1, w.x_m), y0 = std::min(y0, w.y_m), y1 = std::max(y1, w.y_m);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> x(x0, x1), y(y0, y1);
    const double before_m = live.length_m();
    std::vector<double> add_ms, remove_ms;
    while (static_cast<int>(add_ms.size()) < additions) {
      const Weed w{x(rng), y(rng)};
      const auto t0 = std::chrono::steady_clock::now();
      try {
        live.add_weed(w);
      } catch (const std::invalid_argument&) {
        continue;  // within 1 mm of a weed: not timed
      }
      add_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    const double after_m = live.length_m();
    for (int k = 0; k < additions && live.stops().size() > 1; ++k) {
      const int id = live.stops()[1 + rng() % (live.stops().size() - 1)].id;
      const auto t0 = std::chrono::steady_clock::now();
      live.remove_weed(id);
      remove_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    const double add_max = *std::max_element(add_ms.begin(), add_ms.end());
    std::cout << fmt::format("| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {:.2f} |\n", n, additions,
                             percentile(add_ms, 0.5), percentile(add_ms, 0.99), add_max, percentile(remove_ms, 0.5),
                             percentile(remove_ms, 0.99), before_m, after_m)
              << std::flush;
    json += fmt::format("{}{{\"weeds\": {}, \"additions\": {}, \"add_median_ms\": {:.4f}, \"add_p99_ms\": {:.4f}, "
                        "\"add_max_ms\": {:.4f}, \"remove_median_ms\": {:.4f}, \"remove_p99_ms\": {:.4f}}}",
                        s ? ", " : "", n, additions, percentile(add_ms, 0.5), percentile(add_ms, 0.99), add_max,
                        percentile(remove_ms, 0.5), percentile(remove_ms, 0.99));
  }
  json += "]\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
} catch (const std::exception& e) {
  std::cerr << "live_tour_bench: " << e.what() << "\n";
  return 2;
}
