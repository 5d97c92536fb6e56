#include "field_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rumex::dtsp::detail {

void check_field(const std::vector<Weed>& weeds) {
  if (weeds.size() < 2) throw std::invalid_argument("planner: a tour needs at least 2 weeds, got " + std::to_string(weeds.size()));
  for (std::size_t i = 0; i < weeds.size(); ++i)
    if (!std::isfinite(weeds[i].x_m) || !std::isfinite(weeds[i].y_m))
      throw std::invalid_argument("planner: weed " + std::to_string(i) + " has a non-finite coordinate");
    else if (std::fabs(weeds[i].x_m) > kMaxCoordinate_m || std::fabs(weeds[i].y_m) > kMaxCoordinate_m)
      throw std::invalid_argument("planner: weed " + std::to_string(i) + " lies beyond 1e7 m of the origin");
  std::vector<std::size_t> index(weeds.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) {
    return weeds[a].x_m != weeds[b].x_m ? weeds[a].x_m < weeds[b].x_m : weeds[a].y_m < weeds[b].y_m;
  });
  for (std::size_t k = 1; k < index.size(); ++k) {
    const Weed& a = weeds[index[k - 1]];
    const Weed& b = weeds[index[k]];
    if (a.x_m == b.x_m && a.y_m == b.y_m)
      throw std::invalid_argument("planner: weeds " + std::to_string(std::min(index[k - 1], index[k])) + " and " +
                                  std::to_string(std::max(index[k - 1], index[k])) + " are at the same place");
  }
}

void check_options(const PlanOptions& o) {
  if (!(o.turning_radius_m > 0.0) || !std::isfinite(o.turning_radius_m))
    throw std::invalid_argument("planner: turning radius must be a positive number of metres");
  if (o.headings < 1) throw std::invalid_argument("planner: headings (K) must be at least 1");
  if (o.rounds < 0) throw std::invalid_argument("planner: rounds must be >= 0");
  if (o.population < 0) throw std::invalid_argument("planner: population must be >= 0 (0 or 1: one tour)");
  if (o.generations < 1) throw std::invalid_argument("planner: generations must be >= 1");
  if (o.threads != 1 && o.threads != 2) throw std::invalid_argument("planner: threads must be 1 or 2");
  if (o.pause_point && o.threads != 1) throw std::invalid_argument("planner: a pause point needs threads = 1");
  if (o.removal_rounds < -1)
    throw std::invalid_argument("planner: removal rounds must be >= 0, or -1 for 100 per weed");
}

void check_permutation(const std::vector<int>& order, std::size_t weeds, const char* what) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  bool permutation = sorted.size() == weeds;
  for (std::size_t i = 0; permutation && i < sorted.size(); ++i) permutation = sorted[i] == static_cast<int>(i);
  if (!permutation)
    throw std::invalid_argument(std::string("planner: ") + what + " must list every weed exactly once (" +
                                std::to_string(weeds) + " weeds)");
}

std::vector<int> euclidean_order(const std::vector<Weed>& weeds, const PlanOptions& o) {
  if (o.euclidean_order.empty()) return euclidean_tour(weeds).order;
  check_permutation(o.euclidean_order, weeds.size(), "euclidean_order");
  return o.euclidean_order;
}

}  // namespace rumex::dtsp::detail
