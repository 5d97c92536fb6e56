// The plain input shapes of a field as free space sees them: a fence and the
// obstacles inside it, in local metres. No field files, no mission types.
#pragma once

#include <optional>
#include <vector>

namespace rumex::freespace {

// A point in the field's local frame, metres.
struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
};

// A round obstacle (a tree trunk, a post, a trough seen as a disc). radius_m >= 0.
struct Circle {
  Point centre;
  double radius_m = 0.0;
};

// A simple polygon (its edges do not cross), convex or not, either orientation.
// Corners in order, at least 3, the last one not repeating the first: edge i
// runs from corners[i] to corners[(i + 1) % n]. Simplicity is the caller's
// contract (rumex_io checks it on input); it is not checked here.
struct Polygon {
  std::vector<Point> corners;
};

// Everything the robot disc must keep out of. Without a boundary the field is
// unbounded; with one, the robot must stay inside it.
struct FieldShapes {
  std::optional<Polygon> boundary;
  std::vector<Circle> circles;
  std::vector<Polygon> polygons;
};

}  // namespace rumex::freespace
