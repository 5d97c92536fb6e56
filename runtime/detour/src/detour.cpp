// find_detour: checks, the plain Dubins path when it is free, else search and refine.
#include "rumex/detour/detour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "free_link.hpp"
#include "search_parts.hpp"

namespace rumex::detour {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("detour: " + what);
}

}  // namespace

const char* to_string(DetourStatus status) {
  switch (status) {
    case DetourStatus::kFound: return "found";
    case DetourStatus::kStartBlocked: return "start pose blocked";
    case DetourStatus::kGoalBlocked: return "goal pose blocked";
    case DetourStatus::kUnreachable: return "unreachable within the search box";
    case DetourStatus::kLimitReached: return "expansion limit reached";
  }
  return "?";
}

Resolved resolve(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                 double rho_m, const SearchLimits& limits) {
  require(std::isfinite(rho_m) && rho_m > 0.0, "turning radius must be a positive number of metres");
  require(std::isfinite(limits.cell_size_m) && limits.cell_size_m >= 0.0, "cell size must be >= 0 metres");
  require(std::isfinite(limits.cell_size_rho) && limits.cell_size_rho > 0.0, "cell size in radii must be > 0");
  require(limits.heading_bins >= 8, "at least 8 heading bins");
  require(std::isfinite(limits.step_m) && limits.step_m >= 0.0, "step must be >= 0 metres");
  require(std::isfinite(limits.margin_m) && limits.margin_m >= 0.0, "margin must be >= 0 metres");
  require(limits.refine_sweeps >= 0, "refine sweeps must be >= 0");
  require(std::isfinite(limits.heuristic_weight) && limits.heuristic_weight >= 1.0, "heuristic weight must be >= 1");
  Resolved r;
  r.rho_m = rho_m;
  r.cell_m = limits.cell_size_m > 0.0 ? limits.cell_size_m : limits.cell_size_rho * rho_m;
  r.heading_bins = limits.heading_bins;
  r.step_m = limits.step_m > 0.0 ? limits.step_m : 1.5 * r.cell_m;
  const double distance_m = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
  const double margin_m = limits.margin_m > 0.0 ? limits.margin_m : 6.0 * rho_m + 0.5 * distance_m;
  r.x_min_m = std::min(from.x_m, to.x_m) - margin_m;
  r.x_max_m = std::max(from.x_m, to.x_m) + margin_m;
  r.y_min_m = std::min(from.y_m, to.y_m) - margin_m;
  r.y_max_m = std::max(from.y_m, to.y_m) + margin_m;
  if (const auto& fence = space.shapes().boundary) {
    // Nothing outside the fence's box is free: no need to search there.
    double x0 = fence->corners.front().x_m, x1 = x0, y0 = fence->corners.front().y_m, y1 = y0;
    for (const auto& c : fence->corners) {
      x0 = std::min(x0, c.x_m);
      x1 = std::max(x1, c.x_m);
      y0 = std::min(y0, c.y_m);
      y1 = std::max(y1, c.y_m);
    }
    r.x_min_m = std::max(r.x_min_m, x0);
    r.x_max_m = std::min(r.x_max_m, x1);
    r.y_min_m = std::max(r.y_min_m, y0);
    r.y_max_m = std::min(r.y_max_m, y1);
  }
  r.heuristic_weight = limits.heuristic_weight;
  r.max_expansions = limits.max_expansions;
  r.refine_sweeps = limits.refine_sweeps;
  return r;
}

Detour find_detour(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                   double turning_radius_m, const SearchLimits& limits) {
  const dubins::Path plain = dubins::shortest_path(from, to, turning_radius_m);  // checks the poses and radius
  const Resolved r = resolve(space, from, to, turning_radius_m, limits);
  Detour detour;
  detour.length_m = std::numeric_limits<double>::infinity();
  if (space.is_free(plain)) {
    detour.status = DetourStatus::kFound;
    detour.paths = {plain};
    detour.length_m = plain.length_m();
    return detour;
  }
  if (!pose_is_free(space, from, r.rho_m)) {
    detour.status = DetourStatus::kStartBlocked;
    return detour;
  }
  if (!pose_is_free(space, to, r.rho_m)) {
    detour.status = DetourStatus::kGoalBlocked;
    return detour;
  }
  if (goal_is_walled_in(space, from, to, r, r.max_expansions / 10)) {
    detour.status = DetourStatus::kUnreachable;
    return detour;
  }
  LatticeChain found = lattice_search(space, from, to, r);
  detour.status = found.status;
  detour.expansions = found.expansions;
  if (found.status != DetourStatus::kFound) return detour;
  detour.paths = refine_chain(space, std::move(found.links), to, r);
  detour.length_m = 0.0;
  for (const auto& p : detour.paths) detour.length_m += p.length_m();
  return detour;
}

}  // namespace rumex::detour
