// From WGS84 longitude/latitude to a local metric frame and back: the UTM
// zone of the field (via PROJ), shifted so that the field's origin is near
// (0, 0). x points east, y north (UTM grid), in metres; headings in this
// frame are counter-clockwise from grid east.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace rumex::geo {

struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};

struct Metric {
  double x_m = 0.0;
  double y_m = 0.0;
};

// The mean position of a field, longitudes averaged across the antimeridian:
// each is taken relative to the first (within 180 degrees of it), so 179.9 E
// and 179.9 W average to 180, not to 0 (which chose a UTM zone half a world
// away). The result's longitude is in [-180, 180). Needs at least one
// position (throws std::invalid_argument otherwise).
LonLat centre_of(const std::vector<LonLat>& positions);

// Longitude `lon_deg` moved by whole turns to within 180 degrees of `near_deg`.
double unwrapped_longitude(double lon_deg, double near_deg);

class LocalFrame {
 public:
  // The UTM zone that contains `origin`, with `origin` (rounded to whole
  // metres) at (0, 0). Throws std::invalid_argument for a latitude outside
  // UTM's band (84 N .. 80 S) or a non-finite position, std::runtime_error if
  // PROJ cannot build the transformation.
  explicit LocalFrame(const LonLat& origin);
  ~LocalFrame();
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  Metric to_local(const LonLat& p) const;
  LonLat to_lon_lat(const Metric& p) const;

  const std::string& crs() const { return crs_; }  // e.g. "EPSG:32632"
  double origin_easting_m() const { return easting_; }
  double origin_northing_m() const { return northing_; }

 private:
  struct Proj;
  std::unique_ptr<Proj> proj_;
  std::string crs_;
  double easting_ = 0.0, northing_ = 0.0;
};

}  // namespace rumex::geo
