#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rumex/io/field_file.hpp"

namespace rumex::io {
namespace {

using nlohmann::json;

// Line of a byte offset, for parse errors.
int line_of(const std::string& text, std::size_t byte) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min(byte, text.size()), '\n'));
}

struct FeatureContext {
  std::string file;
  std::size_t index = 0;
  std::string name;
  std::string where() const { return fmt::format("{}: feature {}{}", file, index, name.empty() ? "" : " (" + name + ")"); }
};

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
  std::vector<geo::LonLat> ring;
  for (const json& p : coordinates[0]) ring.push_back(position(p, at));
  if (ring.size() >= 2 && ring.front().lon_deg == ring.back().lon_deg && ring.front().lat_deg == ring.back().lat_deg)
    ring.pop_back();  // GeoJSON closes rings by repeating the first position
  if (ring.size() < 3) throw InputError(at.where() + ": a Polygon needs at least 3 distinct corners");
  return ring;
}

struct RawField {
  std::vector<std::pair<geo::LonLat, FeatureContext>> weeds;
  std::vector<geo::LonLat> boundary;
  struct RawObstacle {
    FeatureContext at;
    std::vector<geo::LonLat> outline;  // one position and a radius for a circle
    double radius_m = 0.0;
  };
  std::vector<RawObstacle> obstacles;
};

RawField parse(const std::string& file, const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}:{}: not valid JSON ({})", file, line_of(text, e.byte), e.what()));
  }
  if (!doc.is_object() || doc.value("type", "") != "FeatureCollection" || !doc.contains("features") ||
      !doc["features"].is_array())
    throw InputError(file + ": not a GeoJSON FeatureCollection (\"type\": \"FeatureCollection\" with \"features\")");

  RawField raw;
  bool have_boundary = false;
  for (std::size_t i = 0; i < doc["features"].size(); ++i) {
    const json& feature = doc["features"][i];
    FeatureContext at{file, i, {}};
    if (!feature.is_object() || !feature.contains("geometry") || !feature["geometry"].is_object())
      throw InputError(at.where() + ": not a Feature with a geometry");
    const json properties = feature.value("properties", json::object());
    if (properties.is_object() && properties.contains("name") && properties["name"].is_string())
      at.name = properties["name"].get<std::string>();
    const std::string role =
        properties.is_object() && properties.contains("role") && properties["role"].is_string()
            ? properties["role"].get<std::string>()
            : "weed";
    const json& geometry = feature["geometry"];
    const std::string type = geometry.value("type", "");
    const json coordinates = geometry.value("coordinates", json());

    if (type == "Point" && role == "weed") {
      raw.weeds.push_back({position(coordinates, at), at});
    } else if (type == "Point" && role == "obstacle") {
      if (!properties.contains("radius") || !properties["radius"].is_number())
        throw InputError(at.where() + ": a Point obstacle needs a \"radius\" property in metres");
      const double r = properties["radius"].get<double>();
      if (!std::isfinite(r) || r <= 0.0) throw InputError(at.where() + ": the obstacle's radius must be positive");
      raw.obstacles.push_back({at, {position(coordinates, at)}, r});
    } else if (type == "Polygon" && role == "boundary") {
      if (have_boundary) throw InputError(at.where() + ": a second boundary; a field has one");
      raw.boundary = outer_ring(coordinates, at);
      have_boundary = true;
    } else if (type == "Polygon" && role == "obstacle") {
      raw.obstacles.push_back({at, outer_ring(coordinates, at), 0.0});
    } else {
      throw InputError(at.where() + ": a " + type + " with role \"" + role +
                       "\" is not understood (Point weeds, Polygon boundary, Point or Polygon obstacles)");
    }
  }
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

  geo::LonLat mean{0.0, 0.0};
  for (const auto& [p, at] : raw.weeds) mean.lon_deg += p.lon_deg, mean.lat_deg += p.lat_deg;
  mean.lon_deg /= static_cast<double>(raw.weeds.size());
  mean.lat_deg /= static_cast<double>(raw.weeds.size());
  LoadedField loaded;
  try {
    loaded.frame.emplace(mean);
  } catch (const std::invalid_argument& e) {
    throw InputError(file + ": " + e.what());
  }
  const geo::LocalFrame& frame = *loaded.frame;
  auto local = [&](const geo::LonLat& p) {
    const geo::Metric m = frame.to_local(p);
    return mission::Point{m.x_m, m.y_m};
  };

  mission::Field& field = loaded.field;
  std::map<std::pair<double, double>, std::size_t> seen;  // position -> feature
  for (const auto& [p, at] : raw.weeds) {
    const auto [it, inserted] = seen.emplace(std::pair{p.lon_deg, p.lat_deg}, at.index);
    if (!inserted) throw InputError(at.where() + ": duplicate weed, the same position as feature " + std::to_string(it->second));
    const mission::Point m = local(p);
    field.weeds.push_back({m.x_m, m.y_m});
  }
  for (const geo::LonLat& p : raw.boundary) field.boundary.push_back(local(p));
  for (const auto& o : raw.obstacles) {
    const std::string name = o.at.name.empty() ? "feature " + std::to_string(o.at.index) : o.at.name;
    if (o.outline.size() == 1) {
      field.obstacles.push_back({name, local(o.outline[0]), o.radius_m, {}});
    } else {
      std::vector<mission::Point> outline;
      for (const geo::LonLat& p : o.outline) outline.push_back(local(p));
      field.obstacles.push_back(mission::obstacle_around(name, outline));
    }
  }
  return loaded;
}

LoadedField read_field(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".geojson" || extension == ".json") return read_field_geojson(path);
  if (extension == ".csv") {
    LoadedField loaded;
    loaded.field.weeds = read_field_csv(path);
    return loaded;
  }
  throw InputError(path.string() + ": unknown field format '" + extension + "' (use .csv, .geojson or .json)");
}

}  // namespace rumex::io
