// Heading refinement for a fixed order: the cycle DP over a fine heading set.
#include <algorithm>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cycle_dp.hpp"
#include "edge_length.hpp"
#include "field_checks.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A fine pair's length through free space: its plain Dubins length where
// that path is free, else +infinity. Searching detours for the n fine^2
// pairs would cost thousands of lattice searches for edges no tour keeps;
// the plan's own headings (with their detours) stay a candidate instead.
// `clear_*` is each end's clearance: a path of length L has every point
// within L / 2 of one of its ends, so a pair shorter than twice the smaller
// clearance is free without a check.
double free_or_infinite(const FreeSpaceLengths& space, const dubins::Pose& from, const dubins::Pose& to,
                        double clear_from, double clear_to, double rho) {
  const dubins::Path path = dubins::shortest_path(from, to, rho);
  const double length = path.length_m();
  if (length < 2.0 * std::min(clear_from, clear_to)) return length;
  return space.space().is_free(path) ? length : kInf;
}

}  // namespace

Plan refine_headings(const std::vector<Weed>& weeds, const Plan& plan, int fine, double rho,
                     const std::optional<OpenEnds>& open, const FreeSpaceLengths* free_space) {
  detail::check_field(weeds);
  if (fine < 1) throw std::invalid_argument("refine_headings: fine_headings must be at least 1");
  const int n = static_cast<int>(plan.order.size());
  for (int i : plan.order) (void)weeds.at(i);  // an index out of range throws here, not on a thread
  if (plan.headings_rad.size() != plan.order.size())
    throw std::invalid_argument("refine_headings: one heading per visited weed, please");
  // Through free space, each position also keeps the plan's own heading as
  // candidate `fine`: the plan's tour, detours and all, stays feasible for
  // the DP, so the result is never longer than the plan through free space.
  // Without free space (or where nothing binds) the candidates are today's.
  const int k = free_space ? fine + 1 : fine;
  auto heading = [&](int i, int h) { return h == fine ? plan.headings_rad[i] : 2.0 * std::numbers::pi * h / fine; };
  auto pose = [&](int i, int h) {
    const Weed& w = weeds[plan.order[i]];
    return dubins::Pose{w.x_m, w.y_m, heading(i, h)};
  };
  std::vector<double> clearance(n, kInf);
  if (free_space)
    for (int i = 0; i < n; ++i) {
      const Weed& w = weeds[plan.order[i]];
      clearance[i] = free_space->space().clearance_m(freespace::Point{w.x_m, w.y_m});
    }
  auto pair_length = [&](const dubins::Pose& from, const dubins::Pose& to, double clear_from, double clear_to,
                         bool both_planned) {
    if (!free_space) return dubins::shortest_path(from, to, rho).length_m();
    if (both_planned) return free_space->length_m(from, to, rho);  // the planner's own edge, detour kept
    return free_or_infinite(*free_space, from, to, clear_from, clear_to, rho);
  };
  // edge[i][a * k + b]: from the i-th visited weed with heading a to the
  // next with b. These n k^2 Dubins paths are most of the work (12.8 M
  // at 2000 weeds and 80 headings): on both cores, edges interleaved.
  std::vector<std::vector<double>> edge(n, std::vector<double>(static_cast<std::size_t>(k) * k));
  auto fill_edges = [&](int first, int stride) {
    for (int i = first; i < n; i += stride) {
      const int j = (i + 1) % n;
      for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b)
          edge[i][a * k + b] = pair_length(pose(i, a), pose(j, b), clearance[i], clearance[j], a == fine && b == fine);
    }
  };
  detail::on_two_cores(fill_edges);
  auto edge_cost = [&](int i, int a, int b) { return edge[i][a * k + b]; };
  Plan refined{plan.order, {}, 0.0, !open};
  if (!open) {
    for (int i = 0; const int h : detail::best_cycle_headings(n, k, edge_cost)) refined.headings_rad.push_back(heading(i++, h));
    refined.length_m = dubins_tour_length(weeds, refined.order, refined.headings_rad, rho, free_space);
  } else {
    const double clear_start = free_space ? free_space->space().clearance_m(freespace::Point{open->start.x_m, open->start.y_m}) : kInf;
    const double clear_end =
        free_space && open->end ? free_space->space().clearance_m(freespace::Point{open->end->x_m, open->end->y_m}) : kInf;
    const auto best = detail::best_path_headings(
        n, k, [&](int b) { return pair_length(open->start, pose(0, b), clear_start, clearance[0], b == fine); },
        edge_cost,
        [&](int a) {
          return open->end ? pair_length(pose(n - 1, a), *open->end, clearance[n - 1], clear_end, a == fine) : 0.0;
        });
    for (int i = 0; const int h : best) refined.headings_rad.push_back(heading(i++, h));
    refined.length_m = dubins_path_length(weeds, refined.order, refined.headings_rad, rho, *open, free_space);
  }
  // Every candidate blocked on some edge (no plan heading kept, or a plan
  // whose edge has no detour either): the plan stands as it was.
  if (free_space && !(refined.length_m <= plan.length_m)) {
    Plan kept = plan;
    kept.closed = !open;
    return kept;
  }
  return refined;
}

}  // namespace rumex::dtsp
