// A field from either kind of file, and the checks that need the whole field:
// weeds inside the fence, weeds clear of the obstacles.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "rumex/io/field_file.hpp"
#include "rumex/mission/geometry.hpp"

namespace rumex::io {
namespace {

using mission::Point;

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x_m - a.x_m - t * dx, p.y_m - a.y_m - t * dy);
}

// Inside the obstacle grown by `clearance_m`: its circle, or its polygon.
bool within_clearance(const Point& p, const mission::Obstacle& o, double clearance_m) {
  if (o.outline.empty()) return std::hypot(p.x_m - o.center.x_m, p.y_m - o.center.y_m) < o.radius_m + clearance_m;
  if (mission::inside_polygon(p, o.outline)) return true;
  for (std::size_t i = 0; i < o.outline.size(); ++i)
    if (distance_to_segment(p, o.outline[i], o.outline[(i + 1) % o.outline.size()]) < clearance_m) return true;
  return false;
}

// The first weed (in input order) that stretches the weeds' bounding box
// beyond kMaxFieldExtent_m on a side.
void check_extent(const LoadedField& loaded) {
  const auto& weeds = loaded.field.weeds;
  double x_lo = weeds.front().x_m, x_hi = x_lo, y_lo = weeds.front().y_m, y_hi = y_lo;
  for (std::size_t i = 0; i < weeds.size(); ++i) {
    x_lo = std::min(x_lo, weeds[i].x_m), x_hi = std::max(x_hi, weeds[i].x_m);
    y_lo = std::min(y_lo, weeds[i].y_m), y_hi = std::max(y_hi, weeds[i].y_m);
    if (x_hi - x_lo > kMaxFieldExtent_m || y_hi - y_lo > kMaxFieldExtent_m)
      throw InputError(fmt::format("{}: weed {} ({}) at ({:.1f}, {:.1f}) m makes the field {:.1f} km by {:.1f} km: a "
                                   "field spans at most {:g} km (split a larger one into missions)",
                                   loaded.file, i, loaded.weed_where[i], weeds[i].x_m, weeds[i].y_m,
                                   (x_hi - x_lo) / 1e3, (y_hi - y_lo) / 1e3, kMaxFieldExtent_m / 1e3));
  }
}

void check_weeds_inside_fence(const LoadedField& loaded) {
  const mission::Field& field = loaded.field;
  if (field.boundary.empty()) return;
  std::vector<std::size_t> outside;
  for (std::size_t i = 0; i < field.weeds.size(); ++i)
    if (!mission::inside_polygon({field.weeds[i].x_m, field.weeds[i].y_m}, field.boundary)) outside.push_back(i);
  if (!outside.empty())
    throw InputError(fmt::format("{}: {} {} outside the boundary: the robot may not go there", loaded.file,
                                 weed_list(loaded, outside), outside.size() == 1 ? "lies" : "lie"));
}

}  // namespace

std::string weed_list(const std::vector<std::string>& weed_where, const std::vector<std::size_t>& weeds) {
  constexpr std::size_t kNamed = 3;
  std::string text = weeds.size() == 1 ? "weed " : "weeds ";
  for (std::size_t k = 0; k < std::min(weeds.size(), kNamed); ++k)
    text += fmt::format("{}{} ({})", k == 0 ? "" : ", ", weeds[k], weed_where[weeds[k]]);
  if (weeds.size() > kNamed) text += fmt::format(" and {} more", weeds.size() - kNamed);
  return text;
}

std::string weed_list(const LoadedField& loaded, const std::vector<std::size_t>& weeds) {
  return weed_list(loaded.weed_where, weeds);
}

std::vector<StandingProblem> standing_problems(const LoadedField& loaded, double robot_radius_m) {
  const mission::Field& field = loaded.field;
  std::vector<StandingProblem> problems;
  for (std::size_t i = 0; i < field.weeds.size(); ++i) {
    const Point w{field.weeds[i].x_m, field.weeds[i].y_m};
    const std::size_t n = field.boundary.size();
    if (n > 0 && !mission::inside_polygon(w, field.boundary)) {
      problems.push_back({i, StandingProblem::Kind::kOutsideFence, 0});
      continue;
    }
    // Inside the fence but closer to it than the robot's radius: standing on
    // the weed would put the robot's disc across the fence.
    bool near_fence = false;
    for (std::size_t k = 0; k < n && !near_fence; ++k)
      near_fence = distance_to_segment(w, field.boundary[k], field.boundary[(k + 1) % n]) < robot_radius_m;
    if (near_fence) {
      problems.push_back({i, StandingProblem::Kind::kNearFence, 0});
      continue;
    }
    for (std::size_t o = 0; o < field.obstacles.size(); ++o)
      if (within_clearance(w, field.obstacles[o], robot_radius_m)) {
        problems.push_back({i, StandingProblem::Kind::kInObstacle, o});
        break;
      }
  }
  return problems;
}

std::string describe(const StandingProblem& problem, const LoadedField& loaded, double robot_radius_m) {
  switch (problem.kind) {
    case StandingProblem::Kind::kOutsideFence: return "outside the boundary";
    case StandingProblem::Kind::kNearFence:
      return fmt::format("closer to the boundary than the robot's radius {} m", robot_radius_m);
    case StandingProblem::Kind::kInObstacle:
      return fmt::format("within obstacle {} or the robot's radius {} m of it",
                         loaded.field.obstacles[problem.obstacle].name, robot_radius_m);
  }
  return "unknown";
}

void check_weeds_clear_of_obstacles(const LoadedField& loaded, double robot_radius_m) {
  const std::vector<StandingProblem> problems = standing_problems(loaded, robot_radius_m);
  if (problems.empty()) return;
  // One kind per message: weeds outside the fence first (a field read with
  // WeedsOutside::kKeep), then near it, then those of the first obstacle (in
  // the file's order) that has any.
  auto first = std::min_element(problems.begin(), problems.end(), [](const auto& a, const auto& b) {
    return std::pair(static_cast<int>(a.kind), a.obstacle) < std::pair(static_cast<int>(b.kind), b.obstacle);
  });
  std::vector<std::size_t> weeds;
  for (const StandingProblem& p : problems)
    if (p.kind == first->kind && p.obstacle == first->obstacle) weeds.push_back(p.weed);
  const char* verb = weeds.size() == 1 ? "lies" : "lie";
  const std::string list = weed_list(loaded, weeds);
  switch (first->kind) {
    case StandingProblem::Kind::kOutsideFence:
      throw InputError(fmt::format("{}: {} {} outside the boundary: the robot may not go there", loaded.file, list, verb));
    case StandingProblem::Kind::kNearFence:
      throw InputError(fmt::format("{}: {} {} closer to the boundary than the robot's radius {} m: the robot cannot "
                                   "stand there inside the fence",
                                   loaded.file, list, verb, robot_radius_m));
    case StandingProblem::Kind::kInObstacle:
      throw InputError(fmt::format("{}: {} {} within obstacle {} or the robot's radius {} m of it: the robot cannot "
                                   "stand there",
                                   loaded.file, list, verb, loaded.field.obstacles[first->obstacle].name,
                                   robot_radius_m));
  }
}

LoadedField read_field(const std::filesystem::path& path, WeedsOutside outside) {
  const std::string extension = path.extension().string();
  LoadedField loaded;
  if (extension == ".geojson" || extension == ".json") {
    loaded = read_field_geojson(path);
  } else if (extension == ".csv") {
    std::vector<int> lines;
    loaded.field.weeds = read_field_csv(path, &lines);
    loaded.file = path.string();
    for (int line : lines) loaded.weed_where.push_back("line " + std::to_string(line));
  } else {
    throw InputError(path.string() + ": unknown field format '" + extension + "' (use .csv, .geojson or .json)");
  }
  check_extent(loaded);
  if (outside == WeedsOutside::kRefuse) check_weeds_inside_fence(loaded);
  return loaded;
}

}  // namespace rumex::io
