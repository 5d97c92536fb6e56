// Detours against an independent reference, on single blocked edges: named
// cases (a post, a shed, a gap in a row of trees, an L-shaped fence's inner
// corner) and seeded ones (weed-to-weed edges blocked on a generated field).
// The reference is an A* on a fine lattice with a Euclidean heuristic, short
// arc primitives, a free Dubins shot to the goal from every pose, and no
// smoothing: a different search, at 4x the position and 3x the heading
// resolution, run to its optimum on that lattice.
//
//   detour_bench [--seeded 10] [--seed 2026] [--repeats 5] [--reference-expansions 4000000]
//                [--reference yes|no] [--cell-rho 0.5] [--bins 32] [--sweeps 40] [--weight 1]  (the detour's
//                limits, the cell in turning radii; defaults: SearchLimits')
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "rumex/detour/detour.hpp"
#include "obstacle_shapes.hpp"

using rumex::bench::star;
using rumex::bench::rectangle;
using namespace rumex::freespace;
using rumex::dubins::Path;
using rumex::dubins::Pose;
constexpr double kPi = std::numbers::pi;

namespace {

struct Case {
  std::string name;
  FieldShapes shapes;
  double robot_radius_m = 0.3, rho_m = 0.5;
  Pose from, to;
};

std::vector<Case> named_cases() {
  std::vector<Case> cases;
  cases.push_back({"post r 1 m", FieldShapes{{}, {Circle{{0.0, 0.0}, 1.0}}, {}}, 0.3, 0.5, {-5, 0, 0}, {5, 0, 0}});
  cases.push_back({"post r 0.2 m", FieldShapes{{}, {Circle{{0.0, 0.0}, 0.2}}, {}}, 0.3, 0.5, {-3, 0, 0}, {3, 0, 0}});
  cases.push_back(
      {"shed 2 x 2.5 m", FieldShapes{{}, {}, {rectangle(-1.0, -1.5, 1.0, 1.0)}}, 0.3, 0.5, {-5, 0, 0}, {5, 0, 0}});
  cases.push_back({"shed, turning back", FieldShapes{{}, {}, {rectangle(-1.0, -1.5, 1.0, 1.0)}}, 0.3, 0.5,
                   {-3, 0, 0}, {-3, 0.5, kPi}});
  FieldShapes trees;
  for (int i = -10; i <= 10; ++i) trees.circles.push_back(Circle{{2.0 * i, 0.0}, 0.3});
  cases.push_back({"gap in a row of trees", trees, 0.3, 0.5, {0, -3, kPi / 2}, {0, 3, kPi / 2}});
  cases.push_back({"row of trees, across", trees, 0.3, 0.5, {0.3, -2, 0}, {3.7, 2, kPi}});
  const Polygon fence{{{0, 0}, {20, 0}, {20, 8}, {8, 8}, {8, 20}, {0, 20}}};
  cases.push_back({"L fence, inner corner", FieldShapes{fence, {}, {}}, 0.4, 1.0, {16, 5, kPi / 2}, {5, 16, 0}});
  cases.push_back({"L fence, U-turn at corner", FieldShapes{fence, {}, {}}, 0.4, 1.0, {12, 6, 0}, {6, 12, -kPi / 2}});
  return cases;
}

// Blocked weed-to-weed edges on a 40 m field with a notched fence and 40
// obstacles (circles, convex polygons, stars), like freespace_bench's.
std::vector<Case> seeded_cases(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 40.0), size(0.2, 1.5), turn(0.0, 2.0 * kPi), inner(0.3, 0.7);
  std::uniform_real_distribution<double> reach(2.0, 7.0);
  std::uniform_int_distribution<int> corners(3, 8), points(3, 6), heading(0, 9);
  FieldShapes f;
  f.boundary = Polygon{{{0, 0}, {40, 0}, {40, 28}, {34, 28}, {34, 40}, {24, 40}, {20, 24}, {16, 40}, {0, 40}}};
  for (int i = 0; i < 40; ++i) {
    const double x = coord(rng), y = coord(rng), r = size(rng);
    if (i % 2 == 0) f.circles.push_back({{x, y}, r});
    else if (i % 4 == 1) f.polygons.push_back(star(x, y, r, corners(rng), 1.0, turn(rng)));
    else f.polygons.push_back(star(x, y, r, 2 * points(rng), inner(rng), turn(rng)));
  }
  const FreeSpace space(f, 0.3);
  std::vector<Case> cases;
  while (static_cast<int>(cases.size()) < count) {
    const Pose a{coord(rng), coord(rng), 2.0 * kPi * heading(rng) / 10.0};
    const double d = reach(rng), dir = turn(rng);
    const Pose b{a.x_m + d * std::cos(dir), a.y_m + d * std::sin(dir), 2.0 * kPi * heading(rng) / 10.0};
    if (space.clearance_m(Point{a.x_m, a.y_m}) < 0.0 || space.clearance_m(Point{b.x_m, b.y_m}) < 0.0) continue;
    if (space.is_free(rumex::dubins::shortest_path(a, b, 0.5))) continue;
    cases.push_back({fmt::format("seeded {}", cases.size() + 1), f, 0.3, 0.5, a, b});
  }
  return cases;
}

// ---- The reference: its own search, sharing only FreeSpace and the Dubins closed forms. ----

std::optional<Path> free_shot(const FreeSpace& space, const Pose& a, const Pose& b, double rho_m) {
  std::optional<Path> best;
  for (auto word : rumex::dubins::kAllWords) {
    auto p = rumex::dubins::path_of_word(a, b, rho_m, word);
    if (p && (!best || p->length_m() < best->length_m()) && space.is_free(*p)) best = p;
  }
  return best;
}

struct Reference {
  double length_m = std::numeric_limits<double>::infinity();
  std::size_t expansions = 0;
  bool exhausted_limit = false;
};

Reference reference_length(const Case& c, const FreeSpace& space, std::size_t max_expansions) {
  const double cell_m = c.rho_m / 16.0;
  const int bins = 144;
  const double step_m = 2.0 * kPi * c.rho_m / bins;  // an arc turns exactly one heading bin
  const double margin_m = 4.0 * c.rho_m + 3.0;
  const double x0 = std::min(c.from.x_m, c.to.x_m) - margin_m, y0 = std::min(c.from.y_m, c.to.y_m) - margin_m;
  const double x1 = std::max(c.from.x_m, c.to.x_m) + margin_m, y1 = std::max(c.from.y_m, c.to.y_m) + margin_m;
  const auto ny = static_cast<std::int64_t>((y1 - y0) / cell_m) + 1;
  const auto key = [&](const Pose& p) {
    const auto ix = static_cast<std::int64_t>((p.x_m - x0) / cell_m);
    const auto iy = static_cast<std::int64_t>((p.y_m - y0) / cell_m);
    const double turn = (rumex::dubins::wrap_angle(p.heading_rad) + kPi) / (2 * kPi);
    const auto ih = static_cast<std::int64_t>(std::floor(turn * bins)) % bins;
    return (ix * ny + iy) * bins + ih;
  };
  struct Item {
    double f, g;
    Pose pose;
    bool operator>(const Item& o) const { return f > o.f; }
  };
  const auto h = [&](const Pose& p) { return std::hypot(c.to.x_m - p.x_m, c.to.y_m - p.y_m); };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::unordered_map<std::int64_t, double> g_of;
  open.push({h(c.from), 0.0, c.from});
  g_of[key(c.from)] = 0.0;
  Reference ref;
  while (!open.empty() && open.top().f < ref.length_m) {
    const Item it = open.top();
    open.pop();
    const auto k = key(it.pose);
    if (g_of[k] < it.g) continue;
    if (++ref.expansions > max_expansions) { ref.exhausted_limit = true; break; }
    if (auto shot = free_shot(space, it.pose, c.to, c.rho_m))
      ref.length_m = std::min(ref.length_m, it.g + shot->length_m());
    for (double curvature : {1.0 / c.rho_m, 0.0, -1.0 / c.rho_m}) {
      Path p;
      p.start = it.pose;
      p.pieces = {rumex::dubins::Piece{curvature, step_m}, {}, {}};
      const Pose next = p.end();
      if (next.x_m < x0 || next.x_m > x1 || next.y_m < y0 || next.y_m > y1) continue;
      const auto nk = key(next);
      const double g = it.g + step_m;
      const auto seen = g_of.find(nk);
      if (seen != g_of.end() && seen->second <= g) continue;
      if (!space.is_free(p)) continue;
      g_of[nk] = g;
      open.push({g + h(next), g, next});
    }
  }
  return ref;
}

double seconds_of(auto&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  int seeded = 10, repeats = 5;
  unsigned seed = 2026;
  std::size_t reference_expansions = 4'000'000;
  rumex::detour::SearchLimits limits;
  bool with_reference = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) { std::cerr << "detour_bench: " << arg << " needs a value\n"; return 2; }
    const std::string value = argv[++i];
    if (arg == "--seeded") seeded = std::stoi(value);
    else if (arg == "--seed") seed = static_cast<unsigned>(std::stoul(value));
    else if (arg == "--repeats") repeats = std::max(1, std::stoi(value));
    else if (arg == "--reference-expansions") reference_expansions = std::stoul(value);
    else if (arg == "--cell-rho") limits.cell_size_rho = std::stod(value);
    else if (arg == "--bins") limits.heading_bins = std::stoi(value);
    else if (arg == "--sweeps") limits.refine_sweeps = std::stoi(value);
    else if (arg == "--weight") limits.heuristic_weight = std::stod(value);
    else if (arg == "--reference") with_reference = value != "no";
    else { std::cerr << "detour_bench: unknown option " << arg << "\n"; return 2; }
  }
  std::vector<Case> cases = named_cases();
  for (Case& c : seeded_cases(seeded, seed)) cases.push_back(std::move(c));

  std::cout << "| case | from → to (x m, y m, heading rad) | plain Dubins m | detour m | pieces | expansions | "
               "detour ms | reference m | reference ms | "
               "ratio | fine planner m | fine ms | ratio to best known |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  double worst = 0.0, worst_best = 0.0;
  bool all_ok = true;
  for (const Case& c : cases) {
    const FreeSpace space(c.shapes, c.robot_radius_m);
    rumex::detour::SearchLimits case_limits = limits;
    rumex::detour::Detour d;
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r)
      times.push_back(seconds_of([&] { d = rumex::detour::find_detour(space, c.from, c.to, c.rho_m, case_limits); }));
    std::sort(times.begin(), times.end());
    Reference ref;
    const double ref_s =
        with_reference ? seconds_of([&] { ref = reference_length(c, space, reference_expansions); }) : 0.0;
    // The planner itself at 4x the position and 3x the heading resolution, with long limits.
    rumex::detour::SearchLimits fine_limits;
    fine_limits.cell_size_m = c.rho_m / 8.0;
    fine_limits.heading_bins = 96;
    fine_limits.max_expansions = 2'000'000;
    fine_limits.refine_sweeps = 400;
    rumex::detour::Detour fine;
    const double fine_s = with_reference ? seconds_of([&] {
      fine = rumex::detour::find_detour(space, c.from, c.to, c.rho_m, fine_limits);
    }) : 0.0;
    const double best_known_m = std::min(ref.length_m, fine.found() ? fine.length_m : ref.length_m);
    const double plain_m = rumex::dubins::shortest_path(c.from, c.to, c.rho_m).length_m();
    const double ratio = d.found() && std::isfinite(ref.length_m) ? d.length_m / ref.length_m : NAN;
    const double best_ratio = d.found() && std::isfinite(best_known_m) ? d.length_m / best_known_m : NAN;
    if (std::isfinite(ratio)) worst = std::max(worst, ratio);
    if (std::isfinite(best_ratio)) worst_best = std::max(worst_best, best_ratio);
    // A miss where the reference found a way, or more than 2 % over it (the bar), fails the program.
    all_ok &= (d.found() || !std::isfinite(ref.length_m)) && !(ratio > 1.02);
    const auto pose = [](const Pose& p) {
      return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x_m, p.y_m, p.heading_rad);
    };
    std::cout << fmt::format("| {} | {} → {} | {:.3f} | {} | {} | {} | {:.2f} | {}{} | {:.0f} | {:.4f} | {} | {:.0f} "
                             "| {:.4f} |\n",
                             c.name, pose(c.from), pose(c.to), plain_m,
                             d.found() ? fmt::format("{:.3f}", d.length_m) : to_string(d.status), d.paths.size(),
                             d.expansions, 1e3 * times[times.size() / 2],
                             std::isfinite(ref.length_m) ? fmt::format("{:.3f}", ref.length_m) : "none",
                             ref.exhausted_limit ? " (limit)" : "", 1e3 * ref_s, ratio,
                             fine.found() ? fmt::format("{:.3f}", fine.length_m) : to_string(fine.status), 1e3 * fine_s,
                             best_ratio);
  }
  std::cout << fmt::format("\nworst ratio detour / reference: {:.4f}; detour / best known: {:.4f}\n", worst,
                           worst_best);
  return all_ok ? 0 : 1;
}
