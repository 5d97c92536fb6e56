// Reading fields: what is accepted (a byte-order mark, a field across the
// antimeridian), where each weed came from, and the polygon checks.
#include <catch2/catch.hpp>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "polygon_checks.hpp"
#include "rumex/io/field_file.hpp"

namespace fs = std::filesystem;
using rumex::io::InputError;
using rumex::mission::Point;

namespace {

struct TempFile {
  fs::path path;
  TempFile(const std::string& name, const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "rumex-io-test-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = fs::path(pattern) / name;
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove_all(path.parent_path()); }
};

}  // namespace

TEST_CASE("a CSV field saved with a UTF-8 byte-order mark reads like one without", "[io][csv]") {
  const TempFile file("bom.csv", "\xEF\xBB\xBFx,y\n0,0\n3,1\n");
  const auto loaded = rumex::io::read_field(file.path);
  REQUIRE(loaded.field.weeds.size() == 2);
  CHECK(loaded.field.weeds[1].x_m == 3.0);
  CHECK(loaded.weed_where == std::vector<std::string>{"line 2", "line 3"});
}

TEST_CASE("a GeoJSON field across the antimeridian is projected to the zone beside it, lengths true", "[io][geojson]") {
  // Fiji, 16.5 S: two weeds 0.0002 degrees of longitude either side of 180.
  const TempFile file("fiji.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "east"}, "geometry": {"type": "Point", "coordinates": [179.9999, -16.5]}},
    {"type": "Feature", "properties": {"name": "west"}, "geometry": {"type": "Point", "coordinates": [-179.9999, -16.5]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-179.9999, -16.4999]}}]})");
  const auto loaded = rumex::io::read_field(file.path);
  REQUIRE(loaded.frame);
  CHECK((loaded.frame->crs() == "EPSG:32760" || loaded.frame->crs() == "EPSG:32701"));  // zones 60 and 1 meet at 180
  const auto& w = loaded.field.weeds;
  // 0.0002 degrees of longitude at 16.5 S on WGS84 is 21.35 m (UTM scales it by about 1.0009 there).
  CHECK(std::hypot(w[1].x_m - w[0].x_m, w[1].y_m - w[0].y_m) == Approx(21.35).epsilon(3e-3));
  CHECK(std::hypot(w[2].x_m - w[1].x_m, w[2].y_m - w[1].y_m) == Approx(11.06).epsilon(3e-3));
  CHECK(loaded.weed_where == std::vector<std::string>{"feature 0 (east)", "feature 1 (west)", "feature 2"});
}

TEST_CASE("weeds within an obstacle's clearance are named, a few of them and how many more", "[io][obstacles]") {
  const TempFile file("rocks.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.05, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.050001, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.050002, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.050003, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.050004, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.06, 54.3]}},
    {"type": "Feature", "properties": {"role": "obstacle", "name": "rock", "radius": 1.0},
     "geometry": {"type": "Point", "coordinates": [10.050002, 54.30001]}}]})");
  const auto loaded = rumex::io::read_field(file.path);
  CHECK_THROWS_WITH(rumex::io::check_weeds_clear_of_obstacles(loaded, 0.3),
                    Catch::Contains("rocks.geojson: weeds 0 (feature 0), 1 (feature 1), 2 (feature 2) and 2 more lie "
                                    "within obstacle rock"));
}

TEST_CASE("a weed just outside a polygon obstacle is refused within the robot's radius, accepted beyond it", "[io][obstacles]") {
  const TempFile file("shed.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.05, 54.3]}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [10.051, 54.3]}},
    {"type": "Feature", "properties": {"role": "obstacle", "name": "shed"}, "geometry": {"type": "Polygon", "coordinates":
      [[[10.050003, 54.29999], [10.05005, 54.29999], [10.05005, 54.30001], [10.050003, 54.30001], [10.050003, 54.29999]]]}}]})");
  const auto loaded = rumex::io::read_field(file.path);  // weed 0 is about 0.2 m west of the shed
  CHECK_THROWS_WITH(rumex::io::check_weeds_clear_of_obstacles(loaded, 0.3), Catch::Contains("weed 0 (feature 0)"));
  CHECK_NOTHROW(rumex::io::check_weeds_clear_of_obstacles(loaded, 0.1));
}

TEST_CASE("polygons: a square passes; a bow tie, a fold, two corners and a speck are refused", "[io][polygon]") {
  using rumex::io::detail::check_polygon;
  using rumex::io::detail::distinct_corners;
  const std::vector<Point> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK_NOTHROW(check_polygon(square, "f", "the boundary"));
  CHECK_NOTHROW(check_polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}, "f", "the boundary"));  // a straight corner
  CHECK_THROWS_WITH(check_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "f", "the boundary"),
                    Catch::Contains("f: the boundary is not simple: edges 0 and 2 cross"));
  CHECK_THROWS_WITH(check_polygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}}, "f", "the boundary"), Catch::Contains("fold back"));
  CHECK_THROWS_WITH(check_polygon({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}, "f", "x"), Catch::Contains("touch"));
  CHECK_THROWS_WITH(check_polygon({{0, 0}, {1, 0}}, "f", "x"), Catch::Contains("at least 3 distinct corners, found 2"));
  CHECK_THROWS_WITH(check_polygon({{0, 0}, {0.01, 0}, {0.01, 0.01}}, "f", "x"), Catch::Contains("encloses"));
  CHECK(distinct_corners({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 0}}).size() == 3);
}

TEST_CASE("a CSV field beyond the coordinate bound is refused at its line", "[io][csv]") {
  const TempFile file("far.csv", "x,y\n0,0\n1,1\n-2e7,0\n");
  CHECK_THROWS_AS(rumex::io::read_field(file.path), InputError);
  CHECK_THROWS_WITH(rumex::io::read_field(file.path), Catch::Contains("far.csv:4: (-20000000, 0) lies beyond"));
}

TEST_CASE("the bundled paddock: an L-shaped fence, trees, a trough and a pond, and every dock where the robot can stand",
          "[io][bundled]") {
  const auto loaded = rumex::io::read_field(fs::path(RUMEX_BUNDLED_DATA_DIR) / "paddock.geojson");
  const rumex::mission::Field& field = loaded.field;
  CHECK(field.weeds.size() == 100);
  REQUIRE(field.boundary.size() == 6);
  // Non-convex: one corner turns the other way (the farmyard's notch).
  int reflex = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const Point& a = field.boundary[i];
    const Point& b = field.boundary[(i + 1) % 6];
    const Point& c = field.boundary[(i + 2) % 6];
    reflex += (b.x_m - a.x_m) * (c.y_m - b.y_m) - (b.y_m - a.y_m) * (c.x_m - b.x_m) < 0.0;
  }
  CHECK((reflex == 1 || reflex == 5));  // either orientation
  int circles = 0, polygons = 0;
  for (const auto& o : field.obstacles) (o.outline.empty() ? circles : polygons) += 1;
  CHECK(circles == 6);
  CHECK(polygons == 2);
  CHECK_NOTHROW(rumex::io::check_weeds_clear_of_obstacles(loaded, 0.3));
}

