#include "tour.hpp"

#include <algorithm>

namespace rumex::dtsp::detail {

Plan to_plan(const std::vector<Weed>& weeds, const DubinsCosts& c, Tour t, double rho,
             const std::optional<OpenEnds>& open) {
  Plan plan;
  if (open) {  // drop the anchor at position 0
    for (std::size_t i = 1; i < t.order.size(); ++i) {
      plan.order.push_back(t.order[i]);
      plan.headings_rad.push_back(c.heading_rad(t.heading[i]));
    }
    plan.closed = false;
    plan.length_m = dubins_path_length(weeds, plan.order, plan.headings_rad, rho, *open, c.free_space());
    return plan;
  }
  // Start at weed 0, as every closed plan does.
  const auto at = std::find(t.order.begin(), t.order.end(), 0) - t.order.begin();
  std::rotate(t.order.begin(), t.order.begin() + at, t.order.end());
  std::rotate(t.heading.begin(), t.heading.begin() + at, t.heading.end());
  plan.order = t.order;
  for (int h : t.heading) plan.headings_rad.push_back(c.heading_rad(h));
  plan.length_m = dubins_tour_length(weeds, plan.order, plan.headings_rad, rho, c.free_space());
  return plan;
}

}  // namespace rumex::dtsp::detail
