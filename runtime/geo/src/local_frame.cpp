#include "rumex/geo/local_frame.hpp"

#include <fmt/format.h>
#include <proj.h>

#include <cmath>
#include <stdexcept>

namespace rumex::geo {

// One PROJ context per frame: PROJ contexts are not shared between threads,
// and a frame is cheap next to a field's planning.
struct LocalFrame::Proj {
  PJ_CONTEXT* context = nullptr;
  PJ* transform = nullptr;
  ~Proj() {
    if (transform) proj_destroy(transform);
    if (context) proj_context_destroy(context);
  }
};

double unwrapped_longitude(double lon_deg, double near_deg) {
  return near_deg + std::remainder(lon_deg - near_deg, 360.0);
}

LonLat centre_of(const std::vector<LonLat>& positions) {
  if (positions.empty()) throw std::invalid_argument("the centre of no positions");
  const double first = positions.front().lon_deg;
  LonLat mean{0.0, 0.0};
  for (const LonLat& p : positions) mean.lon_deg += unwrapped_longitude(p.lon_deg, first), mean.lat_deg += p.lat_deg;
  const double n = static_cast<double>(positions.size());
  mean.lat_deg /= n;
  mean.lon_deg = unwrapped_longitude(mean.lon_deg / n, 0.0);
  if (mean.lon_deg >= 180.0) mean.lon_deg -= 360.0;
  return mean;
}

LocalFrame::LocalFrame(const LonLat& origin) : proj_(std::make_unique<Proj>()) {
  if (!std::isfinite(origin.lon_deg) || !std::isfinite(origin.lat_deg) || origin.lat_deg > 84.0 ||
      origin.lat_deg < -80.0 || std::fabs(origin.lon_deg) > 180.0)
    throw std::invalid_argument(
        fmt::format("position lon {} lat {} is outside UTM's coverage (lat 80 S .. 84 N)", origin.lon_deg, origin.lat_deg));
  const int zone = std::min(60, static_cast<int>(std::floor((origin.lon_deg + 180.0) / 6.0)) + 1);
  crs_ = fmt::format("EPSG:{}", (origin.lat_deg >= 0.0 ? 32600 : 32700) + zone);
  proj_->context = proj_context_create();
  PJ* raw = proj_create_crs_to_crs(proj_->context, "EPSG:4326", crs_.c_str(), nullptr);
  if (!raw)
    throw std::runtime_error("PROJ cannot transform EPSG:4326 to " + crs_ + ": " +
                             proj_context_errno_string(proj_->context, proj_context_errno(proj_->context)));
  // EPSG:4326 is latitude first; normalised, PROJ takes longitude first, as GeoJSON does.
  proj_->transform = proj_normalize_for_visualization(proj_->context, raw);
  proj_destroy(raw);
  if (!proj_->transform) throw std::runtime_error("PROJ cannot normalise the axis order of " + crs_);
  const PJ_COORD o = proj_trans(proj_->transform, PJ_FWD, proj_coord(origin.lon_deg, origin.lat_deg, 0, 0));
  easting_ = std::round(o.xy.x);
  northing_ = std::round(o.xy.y);
}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

Metric LocalFrame::to_local(const LonLat& p) const {
  const PJ_COORD c = proj_trans(proj_->transform, PJ_FWD, proj_coord(p.lon_deg, p.lat_deg, 0, 0));
  return {c.xy.x - easting_, c.xy.y - northing_};
}

LonLat LocalFrame::to_lon_lat(const Metric& p) const {
  const PJ_COORD c = proj_trans(proj_->transform, PJ_INV, proj_coord(p.x_m + easting_, p.y_m + northing_, 0, 0));
  return {c.lp.lam, c.lp.phi};
}

}  // namespace rumex::geo
