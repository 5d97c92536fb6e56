#include "rumex/dtsp/synthetic_fields.hpp"

#include <cmath>
#include <random>

namespace rumex::dtsp {

std::vector<Weed> uniform_field(int n, double width_m, double height_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.0, width_m), y(0.0, height_m);
  std::vector<Weed> w(n);
  for (auto& weed : w) weed = {x(rng), y(rng)};
  return w;
}

std::vector<Weed> clustered_field(int n, double width_m, double height_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(0.0, width_m), y(0.0, height_m), u(-0.6, 0.6);
  std::vector<Weed> w;
  while (static_cast<int>(w.size()) < n) {
    const double cx = x(rng), cy = y(rng);
    for (int k = 0; k < 6 && static_cast<int>(w.size()) < n; ++k) w.push_back({cx + u(rng), cy + u(rng)});
  }
  return w;
}

namespace {
double paper_scale(int n) { return std::sqrt(n / 150.0); }
}  // namespace

std::vector<Weed> uniform_field_at_paper_density(int n, std::uint64_t seed) {
  return uniform_field(n, 20.0 * paper_scale(n), 60.0 * paper_scale(n), seed);
}

std::vector<Weed> clustered_field_at_paper_density(int n, std::uint64_t seed) {
  return clustered_field(n, 20.0 * paper_scale(n), 60.0 * paper_scale(n), seed);
}

}  // namespace rumex::dtsp
