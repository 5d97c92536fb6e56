#include "start_pose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rumex/mission/geometry.hpp"

namespace rumex::cli {

void check_start_pose(const std::vector<double>& start, const io::LoadedField& loaded) {
  if (start.size() < 2) return;
  const mission::Field& field = loaded.field;
  const double x = start[0], y = start[1];
  if (!std::isfinite(x) || !std::isfinite(y))
    throw io::InputError(fmt::format("--start {},{}: the position must be finite", x, y));
  double x_lo = field.weeds.front().x_m, x_hi = x_lo, y_lo = field.weeds.front().y_m, y_hi = y_lo;
  for (const dtsp::Weed& w : field.weeds) {
    x_lo = std::min(x_lo, w.x_m), x_hi = std::max(x_hi, w.x_m);
    y_lo = std::min(y_lo, w.y_m), y_hi = std::max(y_hi, w.y_m);
  }
  const double dx = std::max({x_lo - x, 0.0, x - x_hi}), dy = std::max({y_lo - y, 0.0, y - y_hi});
  const double away_m = std::hypot(dx, dy);
  if (away_m > kMaxStartDistance_m)
    throw io::InputError(fmt::format("--start {},{}: {:.0f} m from the weeds of {} (at most {} m; x {:.1f} .. {:.1f}, "
                                     "y {:.1f} .. {:.1f} m): drive the robot to the field first",
                                     x, y, away_m, loaded.file, kMaxStartDistance_m, x_lo, x_hi, y_lo, y_hi));
  if (!field.boundary.empty() && !mission::inside_polygon({x, y}, field.boundary))
    throw io::InputError(fmt::format("--start {},{}: outside the boundary of {}: the robot would drive outside the "
                                     "fence",
                                     x, y, loaded.file));
}

}  // namespace rumex::cli
