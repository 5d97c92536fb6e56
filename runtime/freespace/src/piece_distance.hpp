// Exact smallest distances between a piece (straight or arc) and a point or a
// segment: the closest-point candidates, not samples.
#pragma once

#include "piece_shape.hpp"

namespace rumex::freespace {

double distance_piece_point(const PieceShape& piece, const Vec2& p);

// 0 when the piece crosses or touches the segment a-b.
double distance_piece_segment(const PieceShape& piece, const Vec2& a, const Vec2& b);

}  // namespace rumex::freespace
