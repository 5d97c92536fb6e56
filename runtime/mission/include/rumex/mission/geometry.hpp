// Where a planned path goes where it must not: across the geofence, or
// through an obstacle's clearance.
#pragma once

#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/shapes.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::mission {

bool inside_polygon(const Point& p, const std::vector<Point>& polygon);

// A stretch of segment `segment` of a path, by arc length from its start.
struct Stretch {
  int segment = 0;
  double from_m = 0.0;
  double to_m = 0.0;
  Point first;  // where it begins
};

// Stretches where the robot disc (radius clearance_m, 0: a point) crosses
// the polygon's edge or stands outside it. Exact: every stretch begins at
// the first point of contact (freespace, no sampling gap); it ends where the
// disc is clear again, searched every step_m and refined to a millimetre.
std::vector<Stretch> stretches_outside(const std::vector<dubins::Path>& segments, const std::vector<Point>& polygon,
                                       double clearance_m = 0.0, double step_m = 0.05);

// Stretches where the path comes closer than clearance_m to the obstacle:
// to its circle, or to a polygon obstacle's own outline (not the circle
// around it). Exact in the same way.
std::vector<Stretch> stretches_within(const std::vector<dubins::Path>& segments, const Obstacle& obstacle,
                                      double clearance_m, double step_m = 0.05);

// The field's fence and obstacles as free space sees them: circles as
// circles, polygons as their outlines (not the circle around them).
freespace::FieldShapes field_shapes(const Field& field);

}  // namespace rumex::mission
