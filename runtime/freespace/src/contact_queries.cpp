// First contact along pieces and paths: the earliest exact entry of the piece
// into any item's inflated shape (a disc for a circle, a capsule for an edge),
// or a start already inside an obstacle or outside the fence. Entering an
// obstacle polygon, or leaving the fence, means passing an edge's capsule
// first, so after the start only the items need testing.
#include <cmath>
#include <stdexcept>
#include <string>

#include "entry_spans.hpp"
#include "free_space_state.hpp"

namespace rumex::freespace {
namespace {

// Contacts at the same arc length are ordered by feature then index, so the
// answer does not depend on the order the items are visited in.
bool earlier(const Contact& a, const Contact& b) {
  if (a.arc_length_m != b.arc_length_m) return a.arc_length_m < b.arc_length_m;
  if (a.feature != b.feature) return a.feature < b.feature;
  return a.index < b.index;
}

void keep_earlier(std::optional<Contact>& best, const Contact& candidate) {
  if (!best || earlier(candidate, *best)) best = candidate;
}

// The items a query must test: from the grid, or all of them.
template <class Visit>
void for_each_candidate(const FreeSpace::State& s, const Box& query, Visit&& visit) {
  if (!s.use_grid) {
    for (const Item& item : s.items) {
      if (!visit(item)) return;
    }
    return;
  }
  // Reused per thread: queries run concurrently and must not allocate each time.
  thread_local std::vector<std::uint32_t> ids;
  ids.clear();
  s.item_grid.candidates(query, ids);
  for (std::uint32_t id : ids) {
    const Item& item = s.items[id];
    if (item.box.overlaps(query) && !visit(item)) return;
  }
}

double entry_of(const Item& item, const PieceShape& piece, double rho) {
  if (item.feature == Feature::kCircle) return first_entry_disc(piece, item.a, item.circle_radius_m + rho);
  return first_entry_capsule(piece, item.a, item.b, rho);
}

// A contact at the point itself: the robot disc there reaches into an item,
// or the point is inside an obstacle polygon or outside the fence.
std::optional<Contact> contact_at(const FreeSpace::State& s, const Vec2& p) {
  std::optional<Contact> best;
  const double rho = s.contact_radius_m;
  for_each_candidate(s, Box::around(p, p), [&](const Item& item) {
    const double d = item.feature == Feature::kCircle ? (p - item.a).norm() - item.circle_radius_m
                                                      : distance_point_segment(p, item.a, item.b);
    if (d < rho) keep_earlier(best, {0.0, item.feature, item.index});
    return true;
  });
  const auto test_polygon = [&](std::uint32_t i) {
    if (s.polygon_boxes[i].overlaps(Box::around(p, p)) && inside_polygon(p, s.polygons[i]))
      keep_earlier(best, {0.0, Feature::kPolygon, i});
  };
  if (s.use_grid) {
    thread_local std::vector<std::uint32_t> ids;
    ids.clear();
    s.polygon_grid.candidates(Box::around(p, p), ids);
    for (std::uint32_t i : ids) test_polygon(i);
  } else {
    for (std::uint32_t i = 0; i < s.polygons.size(); ++i) test_polygon(i);
  }
  if (!s.boundary.empty() && !inside_polygon(p, s.boundary))
    keep_earlier(best, {0.0, Feature::kBoundary, nearest_edge(p, s.boundary).edge});
  return best;
}

// The earliest entry along the piece into any item; with `any`, the first
// one found.
std::optional<Contact> contact_along(const FreeSpace::State& s, const PieceShape& piece, bool any) {
  std::optional<Contact> best;
  if (piece.length_m == 0.0) return best;
  const Box query = piece.box();
  for_each_candidate(s, query, [&](const Item& item) {
    const double entry = entry_of(item, piece, s.contact_radius_m);
    if (entry == Spans::kNever) return true;
    keep_earlier(best, {entry, item.feature, item.index});
    return !any;
  });
  return best;
}

void check_path(const dubins::Path& path) {
  const dubins::Pose& p = path.start;
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.heading_rad))
    throw std::invalid_argument("free space: the path's start pose is not finite");
  for (std::size_t i = 0; i < path.pieces.size(); ++i) {
    const dubins::Piece& piece = path.pieces[i];
    if (!std::isfinite(piece.curvature_per_m) || !std::isfinite(piece.length_m) || piece.length_m < 0.0)
      throw std::invalid_argument("free space: the path's piece " + std::to_string(i) +
                                  " needs a finite curvature_per_m and a finite length_m >= 0");
  }
}

std::optional<Contact> scan_path(const FreeSpace::State& s, const dubins::Path& path, bool any) {
  check_path(path);
  if (auto at_start = contact_at(s, Vec2(path.start.x_m, path.start.y_m))) return at_start;
  dubins::Pose pose = path.start;
  double offset_m = 0.0;
  for (const dubins::Piece& piece : path.pieces) {
    if (auto contact = contact_along(s, make_piece_shape(pose, piece), any)) {
      contact->arc_length_m += offset_m;
      return contact;
    }
    offset_m += piece.length_m;
    pose = dubins::advance(pose, piece.curvature_per_m, piece.length_m);
  }
  return std::nullopt;
}

}  // namespace

bool FreeSpace::is_free(const dubins::Path& path) const { return !scan_path(*state_, path, true); }

std::optional<Contact> FreeSpace::first_contact(const dubins::Path& path) const {
  return scan_path(*state_, path, false);
}

std::optional<Contact> FreeSpace::first_contact(const dubins::Pose& from, const dubins::Piece& piece) const {
  const PieceShape shape = make_piece_shape(from, piece);
  if (auto at_start = contact_at(*state_, shape.start)) return at_start;
  return contact_along(*state_, shape, false);
}

}  // namespace rumex::freespace
