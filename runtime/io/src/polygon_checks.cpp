#include "polygon_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rumex/io/field_csv.hpp"

namespace rumex::io::detail {
namespace {

using mission::Point;

bool same(const Point& a, const Point& b) { return a.x_m == b.x_m && a.y_m == b.y_m; }

// Twice the signed area of the triangle a, b, c: > 0 when c is left of a->b.
double cross(const Point& a, const Point& b, const Point& c) {
  return (b.x_m - a.x_m) * (c.y_m - a.y_m) - (b.y_m - a.y_m) * (c.x_m - a.x_m);
}

bool within_box(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x_m, b.x_m) <= p.x_m && p.x_m <= std::max(a.x_m, b.x_m) && std::min(a.y_m, b.y_m) <= p.y_m &&
         p.y_m <= std::max(a.y_m, b.y_m);
}

// Whether segments ab and cd share a point (touching counts).
bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within_box(c, d, a)) || (d2 == 0 && within_box(c, d, b)) || (d3 == 0 && within_box(a, b, c)) ||
         (d4 == 0 && within_box(a, b, d));
}

}  // namespace

std::vector<Point> distinct_corners(const std::vector<Point>& ring) {
  std::vector<Point> out;
  for (const Point& p : ring)
    if (out.empty() || !same(out.back(), p)) out.push_back(p);
  while (out.size() > 1 && same(out.front(), out.back())) out.pop_back();
  return out;
}

void check_polygon(const std::vector<Point>& ring, const std::string& where, const std::string& what) {
  const std::size_t n = ring.size();
  if (n < 3) throw InputError(fmt::format("{}: {} needs at least 3 distinct corners, found {}", where, what, n));
  // Every pair of edges: fences and obstacles have tens of corners, not thousands.
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point &c = ring[j], &d = ring[(j + 1) % n];
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (neighbours) {
        // Neighbours share a corner s; they cross only by folding back along each other.
        const Point& s_corner = j == i + 1 ? b : a;
        const Point& p = j == i + 1 ? a : b;
        const Point& q = j == i + 1 ? d : c;
        const double dot = (p.x_m - s_corner.x_m) * (q.x_m - s_corner.x_m) + (p.y_m - s_corner.y_m) * (q.y_m - s_corner.y_m);
        // Collinear to rounding: projected from lon/lat, a straight fence is straight to about 1e-9.
        const double span = std::hypot(p.x_m - s_corner.x_m, p.y_m - s_corner.y_m) *
                            std::hypot(q.x_m - s_corner.x_m, q.y_m - s_corner.y_m);
        if (std::fabs(cross(p, s_corner, q)) <= 1e-9 * span && dot > 0)
          throw InputError(
              fmt::format("{}: {} is not simple: edges {} and {} fold back onto each other", where, what, i, j));
        continue;
      }
      if (segments_meet(a, b, c, d))
        throw InputError(fmt::format("{}: {} is not simple: edges {} and {} cross or touch", where, what, i, j));
    }
  }
  double twice_area = 0.0;  // the shoelace formula
  for (std::size_t i = 0; i < n; ++i) twice_area += cross({0, 0}, ring[i], ring[(i + 1) % n]);
  if (std::fabs(twice_area) / 2 < kMinPolygonArea_m2)
    throw InputError(fmt::format("{}: {} encloses {:.3g} m^2, less than {} m^2: too small for a fence or an obstacle",
                                 where, what, std::fabs(twice_area) / 2, kMinPolygonArea_m2));
}

}  // namespace rumex::io::detail
