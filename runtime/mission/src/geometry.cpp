#include "rumex/mission/geometry.hpp"

#include <cmath>
#include <functional>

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

// Stretches of the path where `bad` holds at the samples.
std::vector<Stretch> stretches_where(const std::vector<dubins::Path>& segments, double step_m,
                                     const std::function<bool(const Point&)>& bad) {
  std::vector<Stretch> out;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double length = segments[k].length_m();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / step_m)));
    bool open = false;
    for (int i = 0; i <= samples; ++i) {
      const double s = length * i / samples;
      const dubins::Pose pose = segments[k].pose_at(s);
      const Point p{pose.x_m, pose.y_m};
      if (bad(p)) {
        if (!open) out.push_back({static_cast<int>(k), s, s, p});
        out.back().to_m = s;
        open = true;
      } else {
        open = false;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<Stretch> stretches_outside(const std::vector<dubins::Path>& segments, const std::vector<Point>& polygon,
                                       double step_m) {
  if (polygon.size() < 3) return {};
  return stretches_where(segments, step_m, [&](const Point& p) { return !inside_polygon(p, polygon); });
}

std::vector<Stretch> stretches_within(const std::vector<dubins::Path>& segments, const Obstacle& obstacle,
                                      double clearance_m, double step_m) {
  const double keep_out = obstacle.radius_m + clearance_m;
  return stretches_where(segments, step_m, [&](const Point& p) {
    return std::hypot(p.x_m - obstacle.center.x_m, p.y_m - obstacle.center.y_m) < keep_out;
  });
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
