// Where along a piece its point lies inside a half-plane, a disc or a capsule:
// the exact arc-length intervals, from which the first entry follows.
#pragma once

#include <array>
#include <limits>

#include "piece_shape.hpp"

namespace rumex::freespace {

// An open interval of arc length along a piece, metres.
struct Span {
  double begin_m, end_m;
};

// Sorted, disjoint, non-empty open spans within [0, length]. A piece turns at
// most a full circle, so one disc or half-plane gives at most 2 spans and the
// four half-planes of a rectangle at most 5.
class Spans {
 public:
  static constexpr int kCapacity = 8;
  void add(double begin_m, double end_m) {
    if (begin_m < end_m) spans_[count_++] = {begin_m, end_m};
  }
  int size() const { return count_; }
  const Span& operator[](int i) const { return spans_[i]; }
  double first_begin_m() const { return count_ > 0 ? spans_[0].begin_m : kNever; }

  static constexpr double kNever = std::numeric_limits<double>::infinity();

 private:
  std::array<Span, kCapacity> spans_{};
  int count_ = 0;
};

Spans intersect(const Spans& a, const Spans& b);

// Where normal . p < offset_m (normal a unit vector).
Spans where_below(const PieceShape& piece, const Vec2& normal, double offset_m);

// Where |p - centre| < radius_m.
Spans where_inside_disc(const PieceShape& piece, const Vec2& centre, double radius_m);

// The smallest arc length at which the piece is inside the open disc, or
// Spans::kNever.
double first_entry_disc(const PieceShape& piece, const Vec2& centre, double radius_m);

// The same for the capsule of points closer than radius_m to segment a-b:
// the discs at its ends and the rectangle along it.
double first_entry_capsule(const PieceShape& piece, const Vec2& a, const Vec2& b, double radius_m);

}  // namespace rumex::freespace
