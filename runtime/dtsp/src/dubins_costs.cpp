#include "dubins_costs.hpp"

#include <numbers>
#include <thread>

#include "rumex/dubins/dubins.hpp"

namespace rumex::dtsp::detail {

DubinsCosts::DubinsCosts(const std::vector<Weed>& weeds, int headings, double rho)
    : k_(headings), nodes_(static_cast<int>(weeds.size()) * headings) {
  cost_.assign(static_cast<std::size_t>(nodes_) * nodes_, 0.0);
  auto fill_rows = [&](int first, int stride) {
    for (int from = first; from < nodes_; from += stride) {
      const dubins::Pose a{weeds[from / k_].x_m, weeds[from / k_].y_m, heading_rad(from % k_)};
      for (int to = 0; to < nodes_; ++to) {
        if (to / k_ == from / k_) continue;  // never within one weed
        const dubins::Pose b{weeds[to / k_].x_m, weeds[to / k_].y_m, heading_rad(to % k_)};
        cost_[static_cast<std::size_t>(from) * nodes_ + to] = dubins::shortest_path(a, b, rho).length_m();
      }
    }
  };
  std::thread other(fill_rows, 1, 2);  // both cores: rows interleaved
  fill_rows(0, 2);
  other.join();
}

double DubinsCosts::heading_rad(int h) const { return 2.0 * std::numbers::pi * h / k_; }

}  // namespace rumex::dtsp::detail
