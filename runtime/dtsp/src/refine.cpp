// Heading refinement for a fixed order: the cycle DP over a fine heading set.
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cycle_dp.hpp"
#include "field_checks.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp {

Plan refine_headings(const std::vector<Weed>& weeds, const Plan& plan, int fine, double rho,
                     const std::optional<OpenEnds>& open) {
  detail::check_field(weeds);
  if (fine < 1) throw std::invalid_argument("refine_headings: fine_headings must be at least 1");
  const int n = static_cast<int>(plan.order.size());
  auto heading = [&](int h) { return 2.0 * std::numbers::pi * h / fine; };
  // edge[i][a * fine + b]: from the i-th visited weed with heading a to the
  // next with b. These n fine^2 Dubins paths are most of the work (12.8 M
  // at 2000 weeds and 80 headings): on both cores, edges interleaved.
  for (int i : plan.order) (void)weeds.at(i);  // an index out of range throws here, not on a thread
  std::vector<std::vector<double>> edge(n, std::vector<double>(static_cast<std::size_t>(fine) * fine));
  auto fill_edges = [&](int first, int stride) {
    for (int i = first; i < n; i += stride) {
      const Weed& p = weeds[plan.order[i]];
      const Weed& q = weeds[plan.order[(i + 1) % n]];
      for (int a = 0; a < fine; ++a)
        for (int b = 0; b < fine; ++b)
          edge[i][a * fine + b] =
              dubins::shortest_path({p.x_m, p.y_m, heading(a)}, {q.x_m, q.y_m, heading(b)}, rho).length_m();
    }
  };
  detail::on_two_cores(fill_edges);
  auto edge_cost = [&](int i, int a, int b) { return edge[i][a * fine + b]; };
  Plan refined{plan.order, {}, 0.0, !open};
  if (!open) {
    for (int h : detail::best_cycle_headings(n, fine, edge_cost)) refined.headings_rad.push_back(heading(h));
    refined.length_m = dubins_tour_length(weeds, refined.order, refined.headings_rad, rho);
    return refined;
  }
  auto pose = [&](int i, int h) {
    const Weed& w = weeds.at(plan.order[i]);
    return dubins::Pose{w.x_m, w.y_m, heading(h)};
  };
  const auto best = detail::best_path_headings(
      n, fine, [&](int b) { return dubins::shortest_path(open->start, pose(0, b), rho).length_m(); }, edge_cost,
      [&](int a) { return open->end ? dubins::shortest_path(pose(n - 1, a), *open->end, rho).length_m() : 0.0; });
  for (int h : best) refined.headings_rad.push_back(heading(h));
  refined.length_m = dubins_path_length(weeds, refined.order, refined.headings_rad, rho, *open);
  return refined;
}

}  // namespace rumex::dtsp
