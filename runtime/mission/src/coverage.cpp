#include "rumex/mission/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rumex/mission/geometry.hpp"

namespace rumex::mission {
namespace {

constexpr double kMostCells = 1e7;

}  // namespace

bool in_view(const Camera& camera, const dubins::Pose& robot, const Point& p) {
  const double dx = p.x_m - robot.x_m, dy = p.y_m - robot.y_m;
  if (dx * dx + dy * dy > camera.range_m * camera.range_m) return false;
  const double bearing = std::remainder(std::atan2(dy, dx) - robot.heading_rad, 2.0 * std::numbers::pi);
  return std::abs(bearing) <= 0.5 * camera.field_of_view_rad;
}

CoverageGrid::CoverageGrid(const std::vector<Point>& region, double cell_m) : cell_m_(cell_m) {
  if (region.size() < 3) throw std::invalid_argument("coverage: the region needs at least 3 corners");
  if (!(std::isfinite(cell_m) && cell_m > 0.0))
    throw std::invalid_argument("coverage: the cell size must be a positive finite number of metres");
  double x_max = -std::numeric_limits<double>::infinity(), y_max = x_max;
  origin_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const Point& p : region) {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m))
      throw std::invalid_argument("coverage: the region's corners must be finite");
    origin_ = {std::min(origin_.x_m, p.x_m), std::min(origin_.y_m, p.y_m)};
    x_max = std::max(x_max, p.x_m), y_max = std::max(y_max, p.y_m);
  }
  const double columns = std::max(1.0, std::ceil((x_max - origin_.x_m) / cell_m)),
               rows = std::max(1.0, std::ceil((y_max - origin_.y_m) / cell_m));
  if (!(columns * rows <= kMostCells))
    throw std::invalid_argument("coverage: the region's bounding box holds more than 10 million cells; take larger ones");
  columns_ = static_cast<int>(columns);
  rows_ = static_cast<int>(rows);
  index_.assign(static_cast<std::size_t>(columns_) * rows_, -1);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < columns_; ++c) {
      const Point centre{origin_.x_m + (c + 0.5) * cell_m, origin_.y_m + (r + 0.5) * cell_m};
      if (!inside_polygon(centre, region)) continue;
      index_[static_cast<std::size_t>(r) * columns_ + c] = static_cast<int>(centres_.size());
      centres_.push_back(centre);
    }
  seen_.assign(centres_.size(), 0);
  unseen_ = static_cast<int>(centres_.size());
}

int CoverageGrid::cell_at(const Point& p) const {
  const double c = std::floor((p.x_m - origin_.x_m) / cell_m_), r = std::floor((p.y_m - origin_.y_m) / cell_m_);
  if (!(c >= 0 && c < columns_ && r >= 0 && r < rows_)) return -1;
  return index_[static_cast<std::size_t>(r) * columns_ + static_cast<std::size_t>(c)];
}

bool CoverageGrid::seen(const Point& p) const {
  const int cell = cell_at(p);
  return cell >= 0 && seen_[cell];
}

void CoverageGrid::see(const dubins::Pose& robot, const Camera& camera) {
  if (!(std::isfinite(camera.range_m) && camera.range_m >= 0.0 && camera.field_of_view_rad >= 0.0))
    throw std::invalid_argument("coverage: the camera's range and field of view must be finite and >= 0");
  if (!std::isfinite(robot.x_m) || !std::isfinite(robot.y_m) || !std::isfinite(robot.heading_rad)) return;
  // Only the squares of the camera's range around the robot, clamped to the
  // grid before they become integers.
  const double reach = camera.range_m;
  auto square = [&](double v, double origin, int count) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / cell_m_), 0.0, static_cast<double>(count - 1)));
  };
  const int c0 = square(robot.x_m - reach, origin_.x_m, columns_), c1 = square(robot.x_m + reach, origin_.x_m, columns_);
  const int r0 = square(robot.y_m - reach, origin_.y_m, rows_), r1 = square(robot.y_m + reach, origin_.y_m, rows_);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const int cell = index_[static_cast<std::size_t>(r) * columns_ + c];
      if (cell < 0 || seen_[cell] || !in_view(camera, robot, centres_[cell])) continue;
      seen_[cell] = 1;
      --unseen_;
    }
}

std::optional<Point> CoverageGrid::nearest_unseen(const Point& from,
                                                  const std::function<bool(const Point&)>& wanted) const {
  std::optional<Point> best;
  double best_m2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < centres_.size(); ++i) {
    if (seen_[i]) continue;
    const double dx = centres_[i].x_m - from.x_m, dy = centres_[i].y_m - from.y_m, d2 = dx * dx + dy * dy;
    if (d2 < best_m2 && (!wanted || wanted(centres_[i]))) best_m2 = d2, best = centres_[i];
  }
  return best;
}

}  // namespace rumex::mission
