// A surveyed field in a local metric frame: the weeds to visit, the obstacles
// to keep clear of and, optionally, the boundary the robot must stay inside.
// Readers (runtime/io) fill it from CSV or GeoJSON; everything downstream
// works in metres.
#pragma once

#include <string>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::mission {

struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
};

// The controller avoids circles. A polygon obstacle is kept as its outline
// (for drawing and checks) and the circle around it (for the controller).
struct Obstacle {
  std::string name;         // the feature's name or its position in the file
  Point center;
  double radius_m = 0.0;
  std::vector<Point> outline;  // empty for a circle
};

struct Field {
  std::vector<dtsp::Weed> weeds;
  std::vector<Obstacle> obstacles;
  std::vector<Point> boundary;  // closed polygon (last point != first), empty: no geofence
};

// The circle around a polygon: centre at the vertices' mean, radius to the
// farthest vertex. Conservative, which is what a clearance wants.
Obstacle obstacle_around(std::string name, const std::vector<Point>& outline);

}  // namespace rumex::mission
