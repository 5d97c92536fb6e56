// Reading a field from a file of either kind, by extension:
//   .csv                 weeds as x,y in metres (see field_csv.hpp);
//   .geojson or .json    a FeatureCollection in WGS84 lon/lat:
//     Point features are weeds (no "role", or "role": "weed");
//     one Polygon with "role": "boundary" is the geofence;
//     Points with "role": "obstacle" and a "radius" property in metres, and
//     Polygons with "role": "obstacle", are obstacles.
//     Positions are projected to the UTM zone of the weeds' centre (taken
//     across the antimeridian, geo::centre_of), shifted to an origin near
//     the weeds (geo::LocalFrame), and outputs are projected back; every
//     position must lie within 3 degrees of longitude of that centre.
// Every problem is an InputError naming the file and the line or feature.
// Besides the format, a field is checked for sense: coordinates within
// dtsp::kMaxCoordinate_m; polygons (fence and obstacles) simple, without
// holes, with 3 distinct corners and an area; the weeds within
// kMaxFieldExtent_m on a side and inside the fence.
#pragma once

#include <filesystem>
#include <optional>

#include "rumex/geo/local_frame.hpp"
#include "rumex/io/field_csv.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::io {

// One mission's field: the robot drives it at weeding pace (0.5 m/s) from
// one start, so a wider one is a survey mistake or several fields.
inline constexpr double kMaxFieldExtent_m = 10e3;

struct LoadedField {
  mission::Field field;
  std::optional<geo::LocalFrame> frame;  // set for GeoJSON input
  std::string file;  // as given, for messages
  // Where in the file each weed came from, for messages: "line 3" or
  // "feature 2 (a)"; weed_where[i] is field.weeds[i]'s.
  std::vector<std::string> weed_where;
};

// kRefuse: a weed outside the fence is an InputError (the default).
// kKeep: it is kept, for standing_problems to report (--skip-unreachable).
enum class WeedsOutside { kRefuse, kKeep };

LoadedField read_field(const std::filesystem::path& path, WeedsOutside outside = WeedsOutside::kRefuse);

LoadedField read_field_geojson(const std::filesystem::path& path);

// Throws InputError naming the weeds (input index and where, at most a few)
// that lie closer to the boundary than robot_radius_m, or within an
// obstacle's clearance: a circle's radius plus robot_radius_m, or a polygon
// grown by robot_radius_m. The robot could not stand on them without its
// disc crossing the fence or touching the obstacle. (For a field read with
// WeedsOutside::kKeep, weeds outside the fence are named first.)
void check_weeds_clear_of_obstacles(const LoadedField& loaded, double robot_radius_m);

// Why the robot cannot stand on one weed, as check_weeds_clear_of_obstacles
// decides it, for a caller that leaves such weeds out instead.
struct StandingProblem {
  enum class Kind { kOutsideFence, kNearFence, kInObstacle };
  std::size_t weed = 0;  // index into field.weeds
  Kind kind = Kind::kOutsideFence;
  std::size_t obstacle = 0;  // kInObstacle: index into field.obstacles (the first that holds the weed)
};

// Every weed the robot cannot stand on, in index order, one problem each
// (outside the fence before near it, before the obstacles in file order).
std::vector<StandingProblem> standing_problems(const LoadedField& loaded, double robot_radius_m);

// "within obstacle shed or the robot's radius 0.3 m of it", for messages.
std::string describe(const StandingProblem& problem, const LoadedField& loaded, double robot_radius_m);

// "weed 3 (line 5)" or "weeds 3 (line 5), 8 (line 10) and 4 more": input
// indices and where in the file, for a message.
std::string weed_list(const LoadedField& loaded, const std::vector<std::size_t>& weeds);
// The same with weed_where[i] telling where weed i came from.
std::string weed_list(const std::vector<std::string>& weed_where, const std::vector<std::size_t>& weeds);

}  // namespace rumex::io
