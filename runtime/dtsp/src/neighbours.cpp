#include "neighbours.hpp"

#include <algorithm>

#include "field_checks.hpp"

namespace rumex::dtsp::detail {

std::vector<std::vector<int>> nearest_weeds(const std::vector<Weed>& weeds, int m) {
  const int n = static_cast<int>(weeds.size());
  const int count = std::min(m, n - 1);
  std::vector<std::vector<int>> near(n);
  std::vector<int> others;
  for (int a = 0; a < n; ++a) {
    others.clear();
    for (int b = 0; b < n; ++b)
      if (b != a) others.push_back(b);
    std::partial_sort(others.begin(), others.begin() + count, others.end(), [&](int x, int y) {
      const double dx = distance(weeds[a], weeds[x]), dy = distance(weeds[a], weeds[y]);
      return dx != dy ? dx < dy : x < y;
    });
    near[a].assign(others.begin(), others.begin() + count);
  }
  return near;
}

}  // namespace rumex::dtsp::detail
