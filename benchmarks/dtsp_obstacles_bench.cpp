// The coupled planner on fields with a fence and obstacles (issue 13, step
// 3): synthetic fields at the paper's density with circles, convex polygons
// and stars among the weeds, planned blind (plain Dubins lengths, today's
// planner) and with free space (blocked edges cost their detours). Every
// edge of every plan is then checked on its own: its plain path or its
// detour chain, by the exact free-space check.
//
//   dtsp_obstacles_bench [--sizes 150] [--obstacles 20] [--headings 10] [--radii 0.5]
//                        [--fields uniform,clustered] [--time-limit 5] [--seed 2026]
//                        [--cell-rho C] [--bins B] [--sweeps S] [--max-expansions E] [--weight W]
//                        (detour limits, the cell in turning radii; default: FreeSpaceLengths::planning_limits())
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "list_arguments.hpp"
#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "obstacle_fields.hpp"

using rumex::bench::obstacles_among;
using namespace rumex::dtsp;
using rumex::bench::parse_numbers;
using rumex::bench::split_words;
using rumex::dubins::Pose;
using namespace rumex::freespace;
constexpr double kPi = std::numbers::pi;
constexpr double kRobotRadius_m = 0.3;

namespace {

struct Driven {
  double length_m = 0.0;   // each edge's plain path if free, else its detour
  int blocked = 0;         // edges whose plain path is blocked
  int no_way = 0;          // blocked edges with no detour
  int not_free = 0;        // pieces of the driven geometry the exact check rejects (must be 0)
};

// The plan as driven, checked edge by edge without the planner's lengths.
Driven drive(const std::vector<Weed>& w, const Plan& p, double rho, const FreeSpaceLengths& lengths) {
  Driven d;
  const std::size_t n = p.order.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Weed& a = w[p.order[i]];
    const Weed& b = w[p.order[(i + 1) % n]];
    const Pose from{a.x_m, a.y_m, p.headings_rad[i]}, to{b.x_m, b.y_m, p.headings_rad[(i + 1) % n]};
    if (lengths.space().is_free(rumex::dubins::shortest_path(from, to, rho))) {
      d.length_m += rumex::dubins::shortest_path(from, to, rho).length_m();
      continue;
    }
    ++d.blocked;
    const auto chain = lengths.chain(from, to, rho);
    if (!chain.found()) {
      ++d.no_way;
      d.length_m += FreeSpaceLengths::kNoWay_m;
      continue;
    }
    for (const auto& piece : chain.paths) d.not_free += !lengths.space().is_free(piece);
    d.length_m += chain.length_m;
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{150}, obstacle_counts{20}, headings{10};
  std::vector<double> radii{0.5};
  std::vector<std::string> kinds{"uniform", "clustered"};
  double time_limit_s = 5.0;
  std::uint64_t seed = 2026;
  rumex::detour::SearchLimits limits = FreeSpaceLengths::planning_limits();
  double cell_rho = limits.cell_size_rho;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) { std::cerr << "dtsp_obstacles_bench: " << arg << " needs a value\n"; return 2; }
    const std::string value = argv[++i];
    if (arg == "--sizes") sizes = parse_numbers<int>(value);
    else if (arg == "--obstacles") obstacle_counts = parse_numbers<int>(value);
    else if (arg == "--headings") headings = parse_numbers<int>(value);
    else if (arg == "--radii") radii = parse_numbers<double>(value);
    else if (arg == "--fields") kinds = split_words(value);
    else if (arg == "--time-limit") time_limit_s = std::stod(value);
    else if (arg == "--seed") seed = std::stoull(value);
    else if (arg == "--cell-rho") cell_rho = std::stod(value);
    else if (arg == "--bins") limits.heading_bins = std::stoi(value);
    else if (arg == "--sweeps") limits.refine_sweeps = std::stoi(value);
    else if (arg == "--max-expansions") limits.max_expansions = std::stoul(value);
    else if (arg == "--weight") limits.heuristic_weight = std::stod(value);
    else { std::cerr << "dtsp_obstacles_bench: unknown option " << arg << "\n"; return 2; }
  }
  std::cout << "| field | n | obstacles | rho m | K | blind m | blind s | blind: blocked edges | blind: driven m | "
               "aware m | aware s | aware: blocked edges | aware: no way | detours searched | decoupled aware m | "
               "driven pieces not free |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool all_free = true;
  for (const std::string& kind : kinds) {
    for (int n : sizes) {
      const auto w =
          kind == "uniform" ? uniform_field_at_paper_density(n, 2025) : clustered_field_at_paper_density(n, 2025);
      for (int count : obstacle_counts) {
        const FieldShapes shapes = obstacles_among(w, count, seed);
        for (double rho : radii) {
          for (int k : headings) {
            PlanOptions o;
            o.turning_radius_m = rho;
            o.headings = k;
            o.time_limit_s = time_limit_s;
            o.euclidean_order = euclidean_tour(w).order;  // once, outside the timings, as the mission does
            const auto t0 = std::chrono::steady_clock::now();
            const Plan blind = plan_coupled(w, o);
            const double blind_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            rumex::detour::SearchLimits detour_limits = limits;
            detour_limits.cell_size_rho = cell_rho;
            auto lengths = std::make_shared<FreeSpaceLengths>(FreeSpace(shapes, kRobotRadius_m), detour_limits);
            o.free_space = lengths;
            const auto t1 = std::chrono::steady_clock::now();
            const Plan aware = plan_coupled(w, o);
            const double aware_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
            const std::size_t searched = lengths->detours_searched();
            const Plan decoupled = plan_decoupled(w, o);
            const Driven blind_driven = drive(w, blind, rho, *lengths);
            const Driven aware_driven = drive(w, aware, rho, *lengths);
            all_free &= blind_driven.not_free == 0 && aware_driven.not_free == 0;
            std::cout << fmt::format(
                "| {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {} | {:.2f} | {:.2f} | {:.2f} | {} | {} | {} | {:.2f} "
                "| {} |\n",
                kind, n, count, rho, k, blind.length_m, blind_s, blind_driven.blocked, blind_driven.length_m,
                aware.length_m, aware_s, aware_driven.blocked, aware_driven.no_way, searched, decoupled.length_m,
                aware_driven.not_free + blind_driven.not_free);
          }
        }
      }
    }
  }
  return all_free ? 0 : 1;
}
