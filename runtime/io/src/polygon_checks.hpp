// Whether a polygon read from a file can serve as a fence or an obstacle:
// a simple ring (no edge crosses or touches another but its neighbours) with
// at least 3 distinct corners and an area. Holes are refused by the reader.
#pragma once

#include <string>
#include <vector>

#include "rumex/mission/field.hpp"

namespace rumex::io::detail {

// The ring without repeated consecutive corners (nor a last corner equal to
// the first, GeoJSON's closing position).
std::vector<mission::Point> distinct_corners(const std::vector<mission::Point>& ring);

// Throws InputError "<where>: <what> ..." if `ring` (distinct corners, as
// distinct_corners returns) has fewer than 3 corners, less than
// kMinPolygonArea_m2 of area, or is not simple.
inline constexpr double kMinPolygonArea_m2 = 0.01;
void check_polygon(const std::vector<mission::Point>& ring, const std::string& where, const std::string& what);

}  // namespace rumex::io::detail
