// Reading a field from a file of either kind, by extension:
//   .csv                 weeds as x,y in metres (see field_csv.hpp);
//   .geojson or .json    a FeatureCollection in WGS84 lon/lat:
//     Point features are weeds (no "role", or "role": "weed");
//     one Polygon with "role": "boundary" is the geofence;
//     Points with "role": "obstacle" and a "radius" property in metres, and
//     Polygons with "role": "obstacle", are obstacles.
//     Positions are projected to the field's UTM zone, shifted to an origin
//     near the weeds (geo::LocalFrame), and outputs are projected back.
// Every problem is an InputError naming the file and the line or feature.
#pragma once

#include <filesystem>
#include <optional>

#include "rumex/geo/local_frame.hpp"
#include "rumex/io/field_csv.hpp"
#include "rumex/mission/field.hpp"

namespace rumex::io {

struct LoadedField {
  mission::Field field;
  std::optional<geo::LocalFrame> frame;  // set for GeoJSON input
};

LoadedField read_field(const std::filesystem::path& path);

LoadedField read_field_geojson(const std::filesystem::path& path);

}  // namespace rumex::io
