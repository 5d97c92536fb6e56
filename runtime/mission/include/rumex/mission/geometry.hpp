// Where a planned path goes where it must not: outside the geofence, or
// through an obstacle's clearance.
#pragma once

#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/shapes.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::mission {

bool inside_polygon(const Point& p, const std::vector<Point>& polygon);

// The field's fence and obstacles as free space sees them: circles as
// circles, polygons as their outlines (not the circle around them).
freespace::FieldShapes field_shapes(const Field& field);

// A stretch of segment `segment` of a path, by arc length from its start.
struct Stretch {
  int segment = 0;
  double from_m = 0.0;
  double to_m = 0.0;
  Point first;  // where it begins
};

// Stretches where the path leaves the polygon, sampled every step_m.
std::vector<Stretch> stretches_outside(const std::vector<dubins::Path>& segments, const std::vector<Point>& polygon,
                                       double step_m = 0.05);

// Stretches where the path comes closer to the obstacle's circle than clearance_m.
std::vector<Stretch> stretches_within(const std::vector<dubins::Path>& segments, const Obstacle& obstacle,
                                      double clearance_m, double step_m = 0.05);

}  // namespace rumex::mission
