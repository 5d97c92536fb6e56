// The exact generalized-TSP optimum on K headings, by Held and Karp's dynamic
// programming over subsets, extended by a heading per weed: the yardstick
// the coupled search is tested against on fields too large to brute-force.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "dubins_costs.hpp"
#include "field_checks.hpp"
#include "rumex/dtsp/planner.hpp"
#include "tour.hpp"

namespace rumex::dtsp {
namespace {

using detail::DubinsCosts;
using detail::Tour;

constexpr double kUnreached = std::numeric_limits<double>::infinity();

// best[s][j][h]: the shortest way from the first node through exactly the
// weeds of subset s (bit j: the j-th weed of `rest`), ending at rest[j] with
// heading h. Filled in order of s, which puts every subset after its parts.
class SubsetTable {
 public:
  SubsetTable(int weeds, int headings)
      : m_(weeds), k_(headings), values_((std::size_t{1} << weeds) * weeds * headings, kUnreached) {}
  double& at(std::uint32_t s, int j, int h) { return values_[(static_cast<std::size_t>(s) * m_ + j) * k_ + h]; }
  double at(std::uint32_t s, int j, int h) const { return values_[(static_cast<std::size_t>(s) * m_ + j) * k_ + h]; }

 private:
  int m_, k_;
  std::vector<double> values_;
};

// The lengths the table needs, copied into one dense array: between the
// nodes (weed of `rest`, heading), and from and to the first node.
struct Lengths {
  Lengths(const DubinsCosts& c, int first, int first_heading, const std::vector<int>& rest)
      : m(static_cast<int>(rest.size())), k(c.headings()), between(static_cast<std::size_t>(m * k) * m * k),
        from_first(m * k), to_first(m * k) {
    for (int a = 0; a < m; ++a)
      for (int ha = 0; ha < k; ++ha) {
        from_first[a * k + ha] = c(first, first_heading, rest[a], ha);
        to_first[a * k + ha] = c(rest[a], ha, first, first_heading);
        for (int b = 0; b < m; ++b)
          for (int hb = 0; hb < k; ++hb) between[node(a, ha) * m * k + node(b, hb)] = c(rest[a], ha, rest[b], hb);
      }
  }
  std::size_t node(int j, int h) const { return static_cast<std::size_t>(j) * k + h; }
  double operator()(int a, int ha, int b, int hb) const { return between[node(a, ha) * m * k + node(b, hb)]; }

  int m, k;
  std::vector<double> between, from_first, to_first;
};

struct Solution {
  double length = kUnreached;
  Tour tour;
};

// The best tour starting and ending at weed `first` with heading `first_heading`
// (for an open path: at the anchor, whose heading does not matter).
Solution best_from(const DubinsCosts& costs, int first, int first_heading, const std::vector<int>& rest,
                   int anchor) {
  const Lengths c(costs, first, first_heading, rest);
  const int m = c.m, k = c.k;
  const std::uint32_t everything = (std::uint32_t{1} << m) - 1;
  SubsetTable best(m, k);
  for (int j = 0; j < m; ++j)
    for (int h = 0; h < k; ++h) best.at(std::uint32_t{1} << j, j, h) = c.from_first[c.node(j, h)];
  for (std::uint32_t s = 1; s < everything; ++s)
    for (int j = 0; j < m; ++j) {
      if (!(s >> j & 1)) continue;
      for (int h = 0; h < k; ++h) {
        const double so_far = best.at(s, j, h);  // finite: every weed reaches every other
        for (int next = 0; next < m; ++next) {
          if (s >> next & 1) continue;
          const std::uint32_t grown = s | std::uint32_t{1} << next;
          for (int g = 0; g < k; ++g) {
            const double length = so_far + c(j, h, next, g);
            double& slot = best.at(grown, next, g);
            if (length < slot) slot = length;
          }
        }
      }
    }
  Solution out;
  int last = 0, last_heading = 0;
  for (int j = 0; j < m; ++j)
    for (int h = 0; h < k; ++h) {
      const double length = best.at(everything, j, h) + c.to_first[c.node(j, h)];
      if (length < out.length) out.length = length, last = j, last_heading = h;
    }
  // Walk back: the predecessor of each state is the one whose value plus the
  // edge gives the state's value (the same sum, so found exactly).
  std::vector<int> order(m + 1), heading(m + 1);
  order[0] = first;
  heading[0] = first_heading;
  std::uint32_t s = everything;
  for (int position = m; position >= 1; --position) {
    order[position] = rest[last];
    heading[position] = last_heading;
    const double value = best.at(s, last, last_heading);
    s &= ~(std::uint32_t{1} << last);
    if (s == 0) break;
    double closest = kUnreached;
    int from = -1, from_heading = 0;
    for (int j = 0; j < m; ++j) {
      if (!(s >> j & 1)) continue;
      for (int h = 0; h < k; ++h) {
        const double miss = std::abs(best.at(s, j, h) + c(j, h, last, last_heading) - value);
        if (miss < closest) closest = miss, from = j, from_heading = h;
      }
    }
    last = from;
    last_heading = from_heading;
  }
  out.tour = Tour{std::move(order), std::move(heading), anchor};
  return out;
}

}  // namespace

Plan plan_exact(const std::vector<Weed>& weeds, const PlanOptions& options) {
  detail::check_field(weeds);
  detail::check_options(options);
  const int n = static_cast<int>(weeds.size());
  // A closed tour starts at weed 0 and the table holds the other n - 1
  // weeds; an open path starts at its anchor and the table holds all n.
  const int in_table = options.open ? n : n - 1;
  const double states = std::ldexp(1.0, in_table) * in_table * options.headings;
  if (n > kMostExactWeeds || states > kMostExactStates)
    throw std::invalid_argument("exact plan: " + std::to_string(n) + " weeds with " +
                                std::to_string(options.headings) + " headings need " +
                                std::to_string(static_cast<long long>(states)) + " table entries, more than " +
                                std::to_string(static_cast<long long>(kMostExactStates)) + " (at most " +
                                std::to_string(kMostExactWeeds) + " weeds)");
  std::vector<Weed> all = weeds;
  const int anchor = options.open ? n : -1;
  if (options.open) all.push_back({options.open->start.x_m, options.open->start.y_m});
  // Every weed is a candidate of every other: all lengths computed up front.
  std::vector<std::vector<int>> everyone(all.size());
  for (std::size_t a = 0; a < all.size(); ++a)
    for (std::size_t b = 0; b < all.size(); ++b)
      if (a != b) everyone[a].push_back(static_cast<int>(b));
  const DubinsCosts costs(all, options.headings, options.turning_radius_m, everyone, options.open,
                          options.free_space.get());

  const int first = options.open ? anchor : 0;
  std::vector<int> rest;
  for (int w = 0; w < n; ++w)
    if (w != first) rest.push_back(w);
  Solution best;
  for (int h = 0; h < (options.open ? 1 : options.headings); ++h) {
    Solution candidate = best_from(costs, first, h, rest, anchor);
    if (candidate.length < best.length) best = std::move(candidate);
  }
  return detail::to_plan(weeds, costs, best.tour, options.turning_radius_m, options.open);
}

}  // namespace rumex::dtsp
