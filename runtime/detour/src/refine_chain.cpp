// Shortening a free chain: shortcuts, then coordinate descent on the poses between links.
#include <array>
#include <cmath>
#include <numbers>

#include "free_link.hpp"
#include "search_parts.hpp"

namespace rumex::detour {
namespace {

// Consecutive links that fail to connect before a shortcut scan gives up on
// reaching further: a blocked direct link rarely becomes free again a few poses on.
constexpr int kShortcutMisses = 3;

double length_of(const std::vector<dubins::Path>& links) {
  double sum = 0.0;
  for (const auto& l : links) sum += l.length_m();
  return sum;
}

// Poses between links: waypoint i is where link i starts; the last is `to`.
std::vector<dubins::Pose> waypoints_of(const std::vector<dubins::Path>& links, const dubins::Pose& to) {
  std::vector<dubins::Pose> w;
  w.reserve(links.size() + 1);
  for (const auto& l : links) w.push_back(l.start);
  w.push_back(to);
  return w;
}

std::vector<dubins::Path> shortcut(const freespace::FreeSpace& space, const std::vector<dubins::Path>& links,
                                   const dubins::Pose& to, double rho_m) {
  const auto w = waypoints_of(links, to);
  const std::size_t n = links.size();
  std::vector<dubins::Path> out;
  std::size_t i = 0;
  while (i < n) {
    std::size_t reach = i + 1;
    dubins::Path best = links[i];
    if (auto direct = n > i + 1 ? shortest_free_link(space, w[i], w[n], rho_m) : std::nullopt) {
      reach = n;
      best = *direct;
    } else {
      int misses = 0;
      for (std::size_t j = i + 2; j < n && misses < kShortcutMisses; ++j) {
        if (auto link = shortest_free_link(space, w[i], w[j], rho_m)) {
          reach = j;
          best = *link;
          misses = 0;
        } else {
          ++misses;
        }
      }
      // A primitive may have a shorter free word between its own ends.
      if (reach == i + 1)
        if (auto link = shortest_free_link(space, w[i], w[i + 1], rho_m, links[i].length_m())) best = *link;
    }
    out.push_back(best);
    i = reach;
  }
  return out;
}

// Coordinate descent over the poses between links, in place.
void descend(const freespace::FreeSpace& space, std::vector<dubins::Path>& chain, const dubins::Pose& to,
             const Resolved& r) {
  double step_m = 0.5 * r.cell_m;
  double turn_rad = std::numbers::pi / r.heading_bins;
  const double smallest_m = 1e-4 * r.cell_m;
  for (int sweep = 0; sweep < r.refine_sweeps && chain.size() > 1 && step_m > smallest_m; ++sweep) {
    bool improved = false;
    for (std::size_t i = 1; i < chain.size(); ++i) {
      // Waypoint i sits between chain[i - 1] and chain[i].
      const dubins::Pose before = chain[i - 1].start;
      const dubins::Pose after = i + 1 < chain.size() ? chain[i + 1].start : to;
      const double current_m = chain[i - 1].length_m() + chain[i].length_m();
      if (auto direct = shortest_free_link(space, before, after, r.rho_m, current_m)) {
        chain[i - 1] = *direct;
        chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(i));
        improved = true;
        --i;
        continue;
      }
      const dubins::Pose here = chain[i].start;
      const std::array<dubins::Pose, 6> moves = {
          dubins::Pose{here.x_m + step_m, here.y_m, here.heading_rad},
          dubins::Pose{here.x_m - step_m, here.y_m, here.heading_rad},
          dubins::Pose{here.x_m, here.y_m + step_m, here.heading_rad},
          dubins::Pose{here.x_m, here.y_m - step_m, here.heading_rad},
          dubins::Pose{here.x_m, here.y_m, here.heading_rad + turn_rad},
          dubins::Pose{here.x_m, here.y_m, here.heading_rad - turn_rad}};
      for (const dubins::Pose& moved : moves) {
        const double bound_m = chain[i - 1].length_m() + chain[i].length_m();
        // The link out is no shorter than the straight line: a bound on the
        // link in that spares the checks of words too long to gain.
        const double out_at_least_m = std::hypot(after.x_m - moved.x_m, after.y_m - moved.y_m);
        auto in = shortest_free_link(space, before, moved, r.rho_m, bound_m - out_at_least_m);
        if (!in) continue;
        auto out = shortest_free_link(space, moved, after, r.rho_m, bound_m - in->length_m());
        if (!out) continue;
        chain[i - 1] = *in;
        chain[i] = *out;
        improved = true;
        break;
      }
    }
    if (!improved) {
      step_m *= 0.5;
      turn_rad *= 0.5;
    }
  }
}

// A shortcut pass, kept only if it makes the chain shorter: a free direct
// link may be a longer Dubins word than the links it replaces.
bool shortcut_if_shorter(const freespace::FreeSpace& space, std::vector<dubins::Path>& chain, const dubins::Pose& to,
                         double rho_m) {
  std::vector<dubins::Path> shorter = shortcut(space, chain, to, rho_m);
  if (!(length_of(shorter) < length_of(chain))) return false;
  chain = std::move(shorter);
  return true;
}

}  // namespace

std::vector<dubins::Path> refine_chain(const freespace::FreeSpace& space, std::vector<dubins::Path> links,
                                       const dubins::Pose& to, const Resolved& r) {
  shortcut_if_shorter(space, links, to, r.rho_m);
  descend(space, links, to, r);
  // The descent moves poses off the lattice; links blocked before may now be free.
  if (shortcut_if_shorter(space, links, to, r.rho_m)) descend(space, links, to, r);
  return links;
}

}  // namespace rumex::detour
