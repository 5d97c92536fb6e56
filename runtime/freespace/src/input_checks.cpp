// The checks a FreeSpace makes of its inputs, with messages that name the
// shape (boundary, circle obstacle i, polygon obstacle i) and the field.
#include <cmath>
#include <stdexcept>
#include <string>

#include "free_space_state.hpp"

namespace rumex::freespace {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("free space: " + what); }

std::string number(double v) { return std::isnan(v) ? "nan" : std::to_string(v); }

void check_point(const Point& p, const std::string& where) {
  if (!std::isfinite(p.x_m)) fail(where + ": x_m is not finite (" + number(p.x_m) + ")");
  if (!std::isfinite(p.y_m)) fail(where + ": y_m is not finite (" + number(p.y_m) + ")");
}

void check_polygon(const Polygon& polygon, const std::string& name) {
  if (polygon.corners.size() < 3)
    fail(name + ": corners needs at least 3 points, has " + std::to_string(polygon.corners.size()));
  for (std::size_t i = 0; i < polygon.corners.size(); ++i)
    check_point(polygon.corners[i], name + " corner " + std::to_string(i));
}

}  // namespace

void check_inputs(const FieldShapes& shapes, double robot_radius_m, const IndexOptions& options) {
  if (!std::isfinite(robot_radius_m) || robot_radius_m < 0.0)
    fail("robot_radius_m must be a finite number of metres >= 0, got " + number(robot_radius_m));
  if (!std::isfinite(options.cell_size_m) || options.cell_size_m < 0.0)
    fail("IndexOptions cell_size_m must be finite and >= 0 (0: automatic), got " + number(options.cell_size_m));
  if (shapes.boundary) check_polygon(*shapes.boundary, "boundary");
  for (std::size_t i = 0; i < shapes.circles.size(); ++i) {
    const Circle& c = shapes.circles[i];
    const std::string name = "circle obstacle " + std::to_string(i);
    check_point(c.centre, name + " centre");
    if (!std::isfinite(c.radius_m)) fail(name + ": radius_m is not finite (" + number(c.radius_m) + ")");
    if (c.radius_m < 0.0) fail(name + ": radius_m is negative (" + number(c.radius_m) + ")");
  }
  for (std::size_t i = 0; i < shapes.polygons.size(); ++i)
    check_polygon(shapes.polygons[i], "polygon obstacle " + std::to_string(i));
}

}  // namespace rumex::freespace
