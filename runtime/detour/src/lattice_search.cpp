// Hybrid A* over (x, y, heading) with Dubins shots to the goal.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "free_link.hpp"
#include "search_parts.hpp"

namespace rumex::detour {
namespace {

struct Node {
  dubins::Pose pose;
  double g_m = 0.0;   // arc length from `from`
  int parent = -1;
  dubins::Path link;  // the primitive from the parent's pose to this one
};

struct Open {
  double f_m;
  std::uint64_t order;  // insertion order: ties go to the older pose, so the search is deterministic
  int node;
  bool operator>(const Open& o) const { return f_m != o.f_m ? f_m > o.f_m : order > o.order; }
};

class CellKeys {
 public:
  explicit CellKeys(const Resolved& r)
      : r_(r), ny_(static_cast<std::uint64_t>(std::floor((r.y_max_m - r.y_min_m) / r.cell_m)) + 1) {}
  bool inside(const dubins::Pose& p) const {
    return p.x_m >= r_.x_min_m && p.x_m <= r_.x_max_m && p.y_m >= r_.y_min_m && p.y_m <= r_.y_max_m;
  }
  std::uint64_t key(const dubins::Pose& p) const {
    const auto ix = static_cast<std::uint64_t>(std::floor((p.x_m - r_.x_min_m) / r_.cell_m));
    const auto iy = static_cast<std::uint64_t>(std::floor((p.y_m - r_.y_min_m) / r_.cell_m));
    const double turn = (dubins::wrap_angle(p.heading_rad) + std::numbers::pi) / (2.0 * std::numbers::pi);
    const auto ih = static_cast<std::uint64_t>(std::floor(turn * r_.heading_bins)) %
                    static_cast<std::uint64_t>(r_.heading_bins);
    return (ix * ny_ + iy) * static_cast<std::uint64_t>(r_.heading_bins) + ih;
  }

 private:
  const Resolved& r_;
  std::uint64_t ny_;
};

// The forward piece that ends at `to`, started `arc_length_m` before it: a
// left arc driven backwards with the heading turned round is a right arc.
dubins::Path piece_into(const dubins::Pose& to, double curvature_per_m, double arc_length_m, double rho_m) {
  dubins::Pose back = dubins::advance(dubins::Pose{to.x_m, to.y_m, to.heading_rad + std::numbers::pi},
                                      -curvature_per_m, arc_length_m);
  back.heading_rad -= std::numbers::pi;
  return one_piece_path(back, dubins::Piece{curvature_per_m, arc_length_m}, rho_m);
}

}  // namespace

bool goal_is_walled_in(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                       const Resolved& r, std::size_t budget) {
  const CellKeys cells(r);
  const double primitives[3] = {1.0 / r.rho_m, 0.0, -1.0 / r.rho_m};
  std::unordered_set<std::uint64_t> seen{cells.key(to)};
  // Nearest to the start first: an open pocket gives its verdict (no verdict) within a few poses.
  const auto distance_m = [&](const dubins::Pose& p) { return std::hypot(p.x_m - from.x_m, p.y_m - from.y_m); };
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  std::vector<dubins::Pose> poses{to};
  open.push({distance_m(to), 0, 0});
  // A start this near a pose that can reach the goal may be inside the goal's pocket: let the search decide.
  const double near_m = r.step_m + 2.0 * r.cell_m;
  while (!open.empty()) {
    if (poses.size() > budget) return false;
    const dubins::Pose p = poses[open.top().node];
    if (open.top().f_m <= near_m) return false;
    open.pop();
    for (double k : primitives) {
      const dubins::Path link = piece_into(p, k, r.step_m, r.rho_m);
      if (!cells.inside(link.start)) return false;  // the pocket is open to the rest of the box: no verdict
      const std::uint64_t key = cells.key(link.start);
      if (seen.contains(key) || !space.is_free(link)) continue;
      seen.insert(key);
      poses.push_back(link.start);
      open.push({distance_m(link.start), poses.size(), static_cast<int>(poses.size() - 1)});
    }
  }
  return true;
}

LatticeChain lattice_search(const freespace::FreeSpace& space, const dubins::Pose& from, const dubins::Pose& to,
                            const Resolved& r) {
  const CellKeys cells(r);
  const double primitives[3] = {1.0 / r.rho_m, 0.0, -1.0 / r.rho_m};
  std::vector<Node> nodes{Node{from, 0.0, -1, {}}};
  std::unordered_map<std::uint64_t, double> best_g{{cells.key(from), 0.0}};
  std::unordered_set<std::uint64_t> closed;
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  std::uint64_t order = 0;
  open.push({r.heuristic_weight * dubins::shortest_path(from, to, r.rho_m).length_m(), order++, 0});

  LatticeChain result;
  double best_total_m = std::numeric_limits<double>::infinity();
  int best_node = -1;
  std::optional<dubins::Path> best_shot;
  bool limit_reached = false;
  while (!open.empty()) {
    const Open top = open.top();
    if (top.f_m >= best_total_m) break;  // no open pose can lead to a shorter chain
    open.pop();
    const Node node = nodes[top.node];
    if (!closed.insert(cells.key(node.pose)).second) continue;
    if (result.expansions == r.max_expansions) {
      limit_reached = true;
      break;
    }
    ++result.expansions;
    if (auto shot = shortest_free_link(space, node.pose, to, r.rho_m, best_total_m - node.g_m)) {
      best_total_m = node.g_m + shot->length_m();
      best_node = top.node;
      best_shot = shot;
    }
    for (double k : primitives) {
      const dubins::Path link = one_piece_path(node.pose, dubins::Piece{k, r.step_m}, r.rho_m);
      const dubins::Pose next = link.end();
      if (!cells.inside(next)) continue;
      const std::uint64_t key = cells.key(next);
      if (closed.contains(key)) continue;
      const double g = node.g_m + r.step_m;
      const auto seen = best_g.find(key);
      if (seen != best_g.end() && seen->second <= g) continue;
      if (!space.is_free(link)) continue;
      best_g[key] = g;
      nodes.push_back(Node{next, g, top.node, link});
      open.push({g + r.heuristic_weight * dubins::shortest_path(next, to, r.rho_m).length_m(), order++,
                 static_cast<int>(nodes.size() - 1)});
    }
  }

  if (best_node < 0) {
    result.status = limit_reached ? DetourStatus::kLimitReached : DetourStatus::kUnreachable;
    return result;
  }
  result.status = DetourStatus::kFound;
  for (int i = best_node; nodes[i].parent >= 0; i = nodes[i].parent) result.links.push_back(nodes[i].link);
  std::reverse(result.links.begin(), result.links.end());
  result.links.push_back(*best_shot);
  return result;
}

}  // namespace rumex::detour
