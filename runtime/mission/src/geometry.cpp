#include "rumex/mission/geometry.hpp"

#include <cmath>
#include <optional>

#include "rumex/freespace/free_space.hpp"

namespace rumex::mission {

Obstacle obstacle_around(std::string name, const std::vector<Point>& outline) {
  Obstacle o;
  o.name = std::move(name);
  o.outline = outline;
  for (const Point& p : outline) o.center.x_m += p.x_m, o.center.y_m += p.y_m;
  o.center.x_m /= static_cast<double>(outline.size());
  o.center.y_m /= static_cast<double>(outline.size());
  for (const Point& p : outline)
    o.radius_m = std::max(o.radius_m, std::hypot(p.x_m - o.center.x_m, p.y_m - o.center.y_m));
  return o;
}

bool inside_polygon(const Point& p, const std::vector<Point>& polygon) {
  // Even-odd rule: count crossings of a ray toward +x.
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m)) {
      const double x_cross = a.x_m + (p.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m);
      if (p.x_m < x_cross) inside = !inside;
    }
  }
  return inside;
}

namespace {

// The stretches of the path where the robot disc touches what `space`
// forbids, exactly: each begins at a contact freespace finds (no sampling
// gap can hide one) and ends where the disc is clear again, found in steps
// of step_m and refined by bisection to a millimetre.
std::vector<Stretch> contact_stretches(const std::vector<dubins::Path>& segments, const freespace::FreeSpace& space,
                                       double step_m) {
  constexpr double kExitResolution_m = 1e-3;
  std::vector<Stretch> out;
  auto clear_at = [&](const dubins::Path& path, double s) {
    const dubins::Pose p = path.pose_at(s);
    return space.clearance_m(freespace::Point{p.x_m, p.y_m}) > 0.0;
  };
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const dubins::Path& path = segments[k];
    const double length = path.length_m();
    double from = 0.0;
    while (from < length) {
      // The first contact at or after `from`, piece by piece.
      std::optional<double> entry;
      double piece_start = 0.0;
      for (const dubins::Piece& piece : path.pieces) {
        const double piece_end = piece_start + piece.length_m;
        if (piece_end > from) {
          const double begin = std::max(from, piece_start);
          const dubins::Piece rest{piece.curvature_per_m, piece_end - begin};
          if (const auto contact = space.first_contact(path.pose_at(begin), rest)) {
            entry = begin + contact->arc_length_m;
            break;
          }
        }
        piece_start = piece_end;
      }
      if (!entry) break;
      double exit = *entry;
      while (exit < length && !clear_at(path, exit)) exit = std::min(length, exit + step_m);
      if (exit < length) {
        double lo = std::max(*entry, exit - step_m);
        while (exit - lo > kExitResolution_m) {
          const double mid = (lo + exit) / 2;
          (clear_at(path, mid) ? exit : lo) = mid;
        }
      }
      const dubins::Pose first = path.pose_at(*entry);
      out.push_back({static_cast<int>(k), *entry, exit, {first.x_m, first.y_m}});
      from = exit + kExitResolution_m;
    }
  }
  return out;
}

freespace::Point point_of(const Point& p) { return {p.x_m, p.y_m}; }

}  // namespace

std::vector<Stretch> stretches_outside(const std::vector<dubins::Path>& segments, const std::vector<Point>& polygon,
                                       double clearance_m, double step_m) {
  if (polygon.size() < 3) return {};
  freespace::FieldShapes fence;
  fence.boundary.emplace();
  for (const Point& p : polygon) fence.boundary->corners.push_back(point_of(p));
  return contact_stretches(segments, freespace::FreeSpace(fence, clearance_m), step_m);
}

std::vector<Stretch> stretches_within(const std::vector<dubins::Path>& segments, const Obstacle& obstacle,
                                      double clearance_m, double step_m) {
  freespace::FieldShapes shapes;
  if (obstacle.outline.empty()) {
    shapes.circles.push_back({point_of(obstacle.center), obstacle.radius_m});
  } else {
    shapes.polygons.emplace_back();
    for (const Point& p : obstacle.outline) shapes.polygons.back().corners.push_back(point_of(p));
  }
  return contact_stretches(segments, freespace::FreeSpace(shapes, clearance_m), step_m);
}

freespace::FieldShapes field_shapes(const Field& field) {
  auto point = [](const Point& p) { return freespace::Point{p.x_m, p.y_m}; };
  freespace::FieldShapes shapes;
  if (!field.boundary.empty()) {
    shapes.boundary.emplace();
    for (const Point& p : field.boundary) shapes.boundary->corners.push_back(point(p));
  }
  for (const Obstacle& o : field.obstacles) {
    if (o.outline.empty()) {
      shapes.circles.push_back({point(o.center), o.radius_m});
    } else {
      shapes.polygons.emplace_back();
      for (const Point& p : o.outline) shapes.polygons.back().corners.push_back(point(p));
    }
  }
  return shapes;
}

}  // namespace rumex::mission
