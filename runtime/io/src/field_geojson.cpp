// The GeoJSON field reader: a FeatureCollection in WGS84, projected to the
// local frame of its weeds' UTM zone.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "excerpt.hpp"
#include "json_error_position.hpp"
#include "polygon_checks.hpp"
#include "rumex/io/field_file.hpp"

namespace rumex::io {
namespace {

using detail::excerpt;
using nlohmann::json;

// Farther from the weeds' centre, UTM's scale error grows past 0.5 % at the
// equator: no field a robot weeds in one go is that wide.
constexpr double kMaxLongitudeFromCentre_deg = 3.0;
constexpr double kMaxObstacleRadius_m = 1000.0;

struct FeatureContext {
  std::string file;
  std::size_t index = 0;
  std::string name;
  std::string label() const { return fmt::format("feature {}{}", index, name.empty() ? "" : " (" + excerpt(name) + ")"); }
  std::string where() const { return file + ": " + label(); }
};

// The string member `key` of `object`, `fallback` when it is absent.
std::string text_member(const json& object, const char* key, const std::string& fallback, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const json& value = object[key];
  if (!value.is_string())
    throw InputError(fmt::format("{}: \"{}\" must be a string, not {}", where, key, value.type_name()));
  return value.get<std::string>();
}

geo::LonLat position(const json& value, const FeatureContext& at) {
  if (!value.is_array() || value.size() < 2 || !value[0].is_number() || !value[1].is_number())
    throw InputError(at.where() + ": a position must be [longitude, latitude] in degrees");
  const double lon = value[0].get<double>(), lat = value[1].get<double>();
  if (!std::isfinite(lon) || !std::isfinite(lat)) throw InputError(at.where() + ": a coordinate is not finite");
  if (std::fabs(lon) > 180.0 || std::fabs(lat) > 90.0)
    throw InputError(at.where() + fmt::format(": [{}, {}] is not a WGS84 longitude/latitude", lon, lat));
  return {lon, lat};
}

std::vector<geo::LonLat> outer_ring(const json& coordinates, const FeatureContext& at) {
  if (!coordinates.is_array() || coordinates.empty() || !coordinates[0].is_array())
    throw InputError(at.where() + ": a Polygon needs an array of rings");
  if (coordinates.size() > 1)
    throw InputError(fmt::format("{}: a Polygon with {} hole(s): holes are not supported (give the area a hole "
                                 "leaves out as an obstacle Polygon)",
                                 at.where(), coordinates.size() - 1));
  std::vector<geo::LonLat> ring;
  for (const json& p : coordinates[0]) ring.push_back(position(p, at));
  return ring;
}

struct RawObstacle {
  FeatureContext at;
  std::vector<geo::LonLat> outline;  // one position and a radius for a circle
  double radius_m = 0.0;
};

struct RawField {
  std::vector<std::pair<geo::LonLat, FeatureContext>> weeds;
  std::optional<FeatureContext> boundary_at;
  std::vector<geo::LonLat> boundary;
  std::vector<RawObstacle> obstacles;
};

void add_feature(const json& feature, FeatureContext at, RawField& raw) {
  if (!feature.is_object() || !feature.contains("geometry") || !feature["geometry"].is_object())
    throw InputError(at.where() + ": not a Feature with a geometry");
  const json properties = feature.value("properties", json::object());
  at.name = text_member(properties, "name", "", at.where());
  const std::string role = text_member(properties, "role", "weed", at.where());
  const json& geometry = feature["geometry"];
  const std::string type = text_member(geometry, "type", "", at.where() + ": geometry");
  const json coordinates = geometry.value("coordinates", json());

  if (type == "Point" && role == "weed") {
    raw.weeds.push_back({position(coordinates, at), at});
  } else if (type == "Point" && role == "obstacle") {
    if (!properties.contains("radius") || !properties["radius"].is_number())
      throw InputError(at.where() + ": a Point obstacle needs a \"radius\" property in metres");
    const double r = properties["radius"].get<double>();
    if (!(r > 0.0 && r <= kMaxObstacleRadius_m))
      throw InputError(fmt::format("{}: the obstacle's radius must be within (0, {}] m, got {}", at.where(),
                                   kMaxObstacleRadius_m, r));
    raw.obstacles.push_back({at, {position(coordinates, at)}, r});
  } else if (type == "Polygon" && role == "boundary") {
    if (raw.boundary_at) throw InputError(at.where() + ": a second boundary; a field has one");
    raw.boundary = outer_ring(coordinates, at);
    raw.boundary_at = at;
  } else if (type == "Polygon" && role == "obstacle") {
    raw.obstacles.push_back({at, outer_ring(coordinates, at), 0.0});
  } else {
    throw InputError(at.where() + ": a " + excerpt(type) + " with role \"" + excerpt(role) +
                     "\" is not understood (Point weeds, Polygon boundary, Point or Polygon obstacles)");
  }
}

RawField parse(const std::string& file, const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // syntax, and numbers beyond a double
    throw InputError(fmt::format("{}:{}: not valid JSON ({})", file, detail::json_error_line(text),
                                 excerpt(e.what(), 120)));
  }
  if (!doc.is_object() || text_member(doc, "type", "", file) != "FeatureCollection" || !doc.contains("features") ||
      !doc["features"].is_array())
    throw InputError(file + ": not a GeoJSON FeatureCollection (\"type\": \"FeatureCollection\" with \"features\")");
  RawField raw;
  for (std::size_t i = 0; i < doc["features"].size(); ++i) add_feature(doc["features"][i], {file, i, {}}, raw);
  if (raw.weeds.size() < 2)
    throw InputError(file + ": a field needs at least 2 weeds (Point features), found " + std::to_string(raw.weeds.size()));
  return raw;
}

}  // namespace

LoadedField read_field_geojson(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  const RawField raw = parse(file, text.str());

  std::vector<geo::LonLat> weed_positions;
  for (const auto& [p, at] : raw.weeds) weed_positions.push_back(p);
  const geo::LonLat centre = geo::centre_of(weed_positions);
  LoadedField loaded;
  loaded.file = file;
  try {
    loaded.frame.emplace(centre);
  } catch (const std::invalid_argument& e) {
    throw InputError(file + ": " + e.what());
  }
  const geo::LocalFrame& frame = *loaded.frame;
  auto local = [&](const geo::LonLat& p, const FeatureContext& at) {
    const double from_centre = geo::unwrapped_longitude(p.lon_deg, centre.lon_deg) - centre.lon_deg;
    if (std::fabs(from_centre) > kMaxLongitudeFromCentre_deg)
      throw InputError(fmt::format("{}: longitude {} is {:.1f} degrees from the weeds' centre {:.4f}: a field spans "
                                   "at most {} degrees either side",
                                   at.where(), p.lon_deg, std::fabs(from_centre), centre.lon_deg,
                                   kMaxLongitudeFromCentre_deg));
    const geo::Metric m = frame.to_local(p);
    return mission::Point{m.x_m, m.y_m};
  };
  auto local_ring = [&](const std::vector<geo::LonLat>& ring, const FeatureContext& at, const std::string& what) {
    std::vector<mission::Point> outline;
    for (const geo::LonLat& p : ring) outline.push_back(local(p, at));
    outline = detail::distinct_corners(outline);
    detail::check_polygon(outline, at.where(), what);
    return outline;
  };

  mission::Field& field = loaded.field;
  std::map<std::pair<double, double>, std::size_t> seen;  // position -> feature
  for (const auto& [p, at] : raw.weeds) {
    const auto [it, inserted] = seen.emplace(std::pair{p.lon_deg, p.lat_deg}, at.index);
    if (!inserted) throw InputError(at.where() + ": duplicate weed, the same position as feature " + std::to_string(it->second));
    const mission::Point m = local(p, at);
    field.weeds.push_back({m.x_m, m.y_m});
    loaded.weed_where.push_back(at.label());
  }
  if (raw.boundary_at) field.boundary = local_ring(raw.boundary, *raw.boundary_at, "the boundary");
  for (const auto& o : raw.obstacles) {
    const std::string name = o.at.name.empty() ? "feature " + std::to_string(o.at.index) : excerpt(o.at.name);
    if (o.outline.size() == 1)
      field.obstacles.push_back({name, local(o.outline[0], o.at), o.radius_m, {}});
    else
      field.obstacles.push_back(mission::obstacle_around(name, local_ring(o.outline, o.at, "the obstacle")));
  }
  return loaded;
}

}  // namespace rumex::io
