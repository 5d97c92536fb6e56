// Where the robot may drive: exact collision checks of Dubins pieces and paths
// against a fence and obstacles, for a robot that is a disc centred on the path.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/shapes.hpp"

namespace rumex::freespace {

// Which forbidden thing a contact is with.
enum class Feature {
  kBoundary,  // the fence: the robot disc reaches it or leaves the field
  kCircle,    // a circle obstacle
  kPolygon,   // a polygon obstacle
};
const char* to_string(Feature feature);

// The first place along a path (or piece) where the robot disc touches
// something forbidden.
struct Contact {
  // Arc length along the path (or the piece) in metres, in [0, length]: the
  // smallest s whose robot disc reaches into a forbidden place. 0 when the
  // path already starts in contact.
  double arc_length_m = 0.0;
  Feature feature = Feature::kBoundary;
  // kBoundary: the fence edge reached, edge i from corner i to corner i + 1
  // (for a start outside the fence, the nearest edge). kCircle / kPolygon:
  // the obstacle's index in FieldShapes::circles / FieldShapes::polygons.
  std::size_t index = 0;
};

// How queries find the shapes near a piece.
struct IndexOptions {
  // true: a uniform grid over the shapes, built once; a query looks only at
  // the cells the piece's box (grown by the robot radius) covers. false: every
  // query tests every shape (the reference the grid is tested against).
  bool use_grid = true;
  // Grid cell edge in metres; 0 chooses one from the field: twice as many
  // cells as edges and circles over the box around them all.
  double cell_size_m = 0.0;
};

// The field as free space for a disc robot, built once and then only queried.
// A point p of a path is free iff the robot disc around it stays out of every
// obstacle and inside the fence: distance(p, obstacle) >= r for every
// obstacle (and p not inside one), and p inside the boundary with
// distance(p, fence edge) >= r. Answers are exact (no sampling), up to
// kTouchTolerance_m: a disc that reaches into a forbidden place by less than
// that counts as touching it, not as contact, so a path tangent at exactly r
// is free. For radii below 2 kTouchTolerance_m (a point robot) the tolerance
// is reversed: grazing a shape within half of it counts as contact.
//
// Copies share the built state; every query is const and may run on many
// threads at once.
class FreeSpace {
 public:
  static constexpr double kTouchTolerance_m = 1e-9;

  // Throws std::invalid_argument, naming the shape and the field, for a
  // non-finite number, a negative radius, or a polygon of fewer than 3
  // corners. robot_radius_m is the disc's radius, metres, finite and >= 0.
  FreeSpace(FieldShapes shapes, double robot_radius_m, IndexOptions options = {});

  // True iff no point of the path is in contact. Faster than first_contact:
  // it stops at the first contact found, not the first along the path.
  // Throws std::invalid_argument for a non-finite path, a negative piece
  // length, or a piece that turns more than a full circle.
  bool is_free(const dubins::Path& path) const;

  // The first contact along the path, or nothing when it is free.
  std::optional<Contact> first_contact(const dubins::Path& path) const;

  // The first contact along one piece driven from `from`, arc length measured
  // from `from`; or nothing.
  std::optional<Contact> first_contact(const dubins::Pose& from, const dubins::Piece& piece) const;

  // Signed distance, metres, from `p` to the nearest forbidden place, less the
  // robot radius: >= 0 where the robot may stand, negative where its disc
  // overlaps something (inside an obstacle or outside the fence the distance
  // itself is negative, the depth). +infinity for an empty field. Looks at
  // every shape (no grid): O(corners + circles).
  double clearance_m(Point p) const;

  // The smallest distance between the path and a forbidden place, less the
  // robot radius, exactly (closest points of arcs and segments). Where the
  // path reaches into a forbidden place the distance is 0, so the result is
  // never below -robot_radius_m: it is a margin, not a penetration depth.
  // Looks at every shape (no grid).
  double clearance_m(const dubins::Path& path) const;

  double robot_radius_m() const;
  const FieldShapes& shapes() const;

  struct State;  // the built shapes and index (free_space_state.hpp)

 private:
  std::shared_ptr<const State> state_;
};

}  // namespace rumex::freespace
