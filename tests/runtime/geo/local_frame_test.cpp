// The local metric frame of a GeoJSON field: UTM zone choice, the origin,
// round trips, and distances that match the geodesy.
#include <catch2/catch.hpp>

#include <cmath>

#include "rumex/geo/local_frame.hpp"

using rumex::geo::LocalFrame;

TEST_CASE("the frame is the UTM zone of the field, with its origin at (0, 0)", "[geo]") {
  CHECK(LocalFrame({10.05, 54.3}).crs() == "EPSG:32632");   // Kiel: zone 32 north
  CHECK(LocalFrame({-3.0, 40.4}).crs() == "EPSG:32630");    // Madrid: zone 30 north
  CHECK(LocalFrame({151.2, -33.9}).crs() == "EPSG:32756");  // Sydney: zone 56 south
  const LocalFrame frame({9.0, 54.0});                      // on zone 32's central meridian
  CHECK(frame.origin_easting_m() == 500000.0);              // UTM's false easting
  const auto origin = frame.to_local({9.0, 54.0});
  CHECK(std::fabs(origin.x_m) < 0.5);  // the origin is rounded to whole metres
  CHECK(std::fabs(origin.y_m) < 0.5);
}

TEST_CASE("lon/lat -> metres -> lon/lat returns to the same point", "[geo]") {
  const LocalFrame frame({10.05, 54.3});
  for (double dlon : {-0.01, 0.0, 0.003, 0.02})
    for (double dlat : {-0.01, 0.0, 0.004}) {
      const rumex::geo::LonLat p{10.05 + dlon, 54.3 + dlat};
      const auto back = frame.to_lon_lat(frame.to_local(p));
      CHECK(back.lon_deg == Approx(p.lon_deg).margin(1e-10));
      CHECK(back.lat_deg == Approx(p.lat_deg).margin(1e-10));
    }
}

TEST_CASE("distances in the frame are metres on the ground", "[geo]") {
  // On the central meridian, UTM scales by k0 = 0.9996; one thousandth of a
  // degree of latitude at 54 N is 111.30 m of meridian arc (WGS84).
  const LocalFrame frame({9.0, 54.0});
  const auto a = frame.to_local({9.0, 54.0}), b = frame.to_local({9.0, 54.001});
  CHECK(b.y_m - a.y_m == Approx(0.9996 * 111.30).epsilon(2e-4));
  CHECK(std::fabs(b.x_m - a.x_m) < 1e-6);
}

TEST_CASE("positions UTM does not cover are refused", "[geo]") {
  CHECK_THROWS_AS(LocalFrame({10.0, 85.0}), std::invalid_argument);
  CHECK_THROWS_AS(LocalFrame({10.0, -81.0}), std::invalid_argument);
  CHECK_THROWS_AS(LocalFrame({std::nan(""), 50.0}), std::invalid_argument);
}

TEST_CASE("a field across the antimeridian is centred on it, in the zone beside it", "[geo][antimeridian]") {
  // 0.02 degrees either side of 180: the plain mean of the longitudes is 0,
  // the zone of Greenwich, 120 degrees and more from the field.
  const auto centre = rumex::geo::centre_of({{179.99, -16.5}, {-179.99, -16.5}, {179.995, -16.49}, {-179.995, -16.49}});
  CHECK(std::fabs(std::fabs(centre.lon_deg) - 180.0) < 1e-9);
  CHECK(centre.lat_deg == Approx(-16.495));
  const LocalFrame frame(rumex::geo::centre_of({{179.97, -16.5}, {-179.99, -16.5}}));  // mean 179.99
  CHECK(frame.crs() == "EPSG:32760");                                                  // zone 60 south
  // The two weeds 0.04 degrees of longitude apart: about 4.27 km at 16.5 S, not thousands.
  const auto a = frame.to_local({179.97, -16.5}), b = frame.to_local({-179.99, -16.5});
  CHECK(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) == Approx(0.04 * 111.32e3 * std::cos(16.5 * M_PI / 180)).epsilon(2e-3));
}

TEST_CASE("the centre of fields away from the antimeridian is the plain mean", "[geo]") {
  const auto centre = rumex::geo::centre_of({{10.0, 54.0}, {10.2, 54.2}});
  CHECK(centre.lon_deg == Approx(10.1));
  CHECK(centre.lat_deg == Approx(54.1));
  CHECK(rumex::geo::centre_of({{-179.0, 0.0}, {-178.0, 0.0}}).lon_deg == Approx(-178.5));
  CHECK_THROWS_AS(rumex::geo::centre_of({}), std::invalid_argument);
}
