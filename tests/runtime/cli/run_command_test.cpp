// `rumex run` and `rumex simulate` end to end on the bundled small field: the
// files exist, parse and agree with each other, and every limit holds when
// checked again from the log alone. GeoJSON in and out; bad input refused.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "../../support/cli_runner.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/geo/local_frame.hpp"

namespace fs = std::filesystem;
using namespace rumex::test;
using nlohmann::json;

namespace {

const fs::path kSmallField = fs::path(RUMEX_SOURCE_DIR) / "data" / "small_field.csv";

std::vector<rumex::dtsp::Weed> field_weeds() {
  std::vector<rumex::dtsp::Weed> weeds;
  for (const auto& row : csv_rows(kSmallField)) weeds.push_back({std::stod(row.at("x")), std::stod(row.at("y"))});
  return weeds;
}

}  // namespace

TEST_CASE("rumex run on the small field: files that agree, every weed, every limit", "[cli][run][e2e]") {
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", out.string(), "--quiet"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("violations: none"));
  for (const char* name : {"tour.csv", "tour_decoupled.csv", "plan.json", "path.csv", "drive_path.csv", "log.csv",
                           "metrics.json", "map.svg", "planners.svg", "timeseries.svg"}) {
    INFO(name);
    CHECK(fs::exists(out / name));
  }
  for (const char* svg : {"map.svg", "planners.svg", "timeseries.svg"}) {
    const std::string text = read(out / svg);
    CHECK(text.rfind("<svg", 0) == 0);
    CHECK(text.find("</svg>") != std::string::npos);
  }

  // The tour visits every weed once, at the field's positions.
  const auto weeds = field_weeds();
  std::vector<int> order;
  std::vector<double> headings;
  for (const auto& row : csv_rows(out / "tour.csv")) {
    const int i = std::stoi(row.at("index"));
    CHECK(std::stod(row.at("x")) == weeds[i].x_m);
    CHECK(std::stod(row.at("y")) == weeds[i].y_m);
    order.push_back(i);
    headings.push_back(std::stod(row.at("heading")));
  }
  std::set<int> visited(order.begin(), order.end());
  CHECK(visited.size() == weeds.size());
  CHECK(order.size() == weeds.size());

  const json plan = json::parse(read(out / "plan.json"));
  const json metrics = json::parse(read(out / "metrics.json"));
  CHECK(plan["length_m"].get<double>() ==
        Approx(rumex::dtsp::dubins_tour_length(weeds, order, headings, 0.55)).epsilon(1e-9));
  CHECK(metrics["tour_length_m"].get<double>() == plan["length_m"].get<double>());
  CHECK(metrics["lower_bound_m"].get<double>() <= metrics["tour_length_m"].get<double>());
  CHECK(metrics["weeds_total"] == 12);
  CHECK(metrics["weeds_reached"] == 12);
  CHECK(metrics["max_final_error_m"].get<double>() <= 0.05);
  CHECK(metrics["constraint_violations"] == 0);
  CHECK(metrics["finished"] == true);
  std::set<int> treated;
  for (const auto& v : metrics["visits"]) {
    CHECK(v["final_error_m"].get<double>() <= 0.05);
    treated.insert(v["weed"].get<int>());
  }
  CHECK(treated == visited);
  // Where the time went, against the floor of the same drive.
  const json& time = metrics["time"];
  CHECK(time["mission_s"].get<double>() ==
        Approx(time["driving_s"].get<double>() + time["stopping_s"].get<double>() + time["dwelling_s"].get<double>()));
  CHECK(time["floor_s"].get<double>() > 12.0);  // at least the twelve dwells
  CHECK(time["floor_s"].get<double>() < time["mission_s"].get<double>());
  CHECK(time["weeds_per_hour"].get<double>() == Approx(12 * 3600.0 / time["mission_s"].get<double>()));
  CHECK_THAT(r.out, Catch::Contains("weeds per hour"));

  // The limits again, from the log alone: box, rate and turning radius.
  const auto log = csv_rows(out / "log.csv");
  REQUIRE(log.size() > 100);
  double v_before = 0.0, w_before = 0.0, t_before = -1.0, driven = 0.0;
  double x_before = std::stod(log.front().at("x")), y_before = std::stod(log.front().at("y"));
  for (const auto& row : log) {
    const double t = std::stod(row.at("t_s")), v = std::stod(row.at("v")), w = std::stod(row.at("omega"));
    INFO("t = " << t);
    CHECK(t > t_before);
    CHECK(v >= -1e-6);
    CHECK(v <= 0.5 + 1e-6);
    CHECK(std::fabs(w) <= 1.9 + 1e-6);
    CHECK(v >= 0.5 * std::fabs(w) - 1e-5);        // the log rounds to 1e-6
    CHECK(std::fabs(v - v_before) <= 0.05 + 1e-5);
    CHECK(std::fabs(w - w_before) <= 0.19 + 1e-5);
    const double x = std::stod(row.at("x")), y = std::stod(row.at("y"));
    driven += std::hypot(x - x_before, y - y_before);
    x_before = x, y_before = y, v_before = v, w_before = w, t_before = t;
  }
  CHECK(log.back().at("phase") == "done");
  CHECK(driven == Approx(metrics["driven_length_m"].get<double>()).epsilon(1e-4));
  fs::remove_all(dir);
}

TEST_CASE("rumex simulate drives a tour written by rumex plan", "[cli][simulate][e2e]") {
  const fs::path dir = fresh_folder();
  const CommandRun planned = run_rumex_command({"plan", kSmallField.string(), "--out", (dir / "plan").string()});
  REQUIRE(planned.code == 0);
  const CommandRun r = run_rumex_command({"simulate", (dir / "plan" / "tour.csv").string(), "--field",
                                          kSmallField.string(), "--out", (dir / "sim").string(), "--dwell", "0.5"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const json metrics = json::parse(read(dir / "sim" / "metrics.json"));
  CHECK(metrics["weeds_reached"] == 12);
  CHECK(metrics["constraint_violations"] == 0);
  CHECK(metrics["tour_length_m"].get<double>() ==
        Approx(json::parse(read(dir / "plan" / "plan.json"))["length_m"].get<double>()).epsilon(1e-12));
  fs::remove_all(dir);
}

namespace {

// Four weeds around (10.05 E, 54.30 N), about 3 m apart, with a boundary and
// a point obstacle well away from them.
std::string small_geojson(const std::string& extra_feature = "") {
  std::string features = R"(
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [10.05000, 54.30000]}},
    {"type": "Feature", "properties": {"name": "b"}, "geometry": {"type": "Point", "coordinates": [10.05005, 54.30002]}},
    {"type": "Feature", "properties": {"name": "c"}, "geometry": {"type": "Point", "coordinates": [10.05001, 54.30004]}},
    {"type": "Feature", "properties": {"name": "d"}, "geometry": {"type": "Point", "coordinates": [10.04996, 54.30002]}},
    {"type": "Feature", "properties": {"role": "boundary"}, "geometry": {"type": "Polygon", "coordinates":
      [[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]]]}},
    {"type": "Feature", "properties": {"role": "obstacle", "name": "stone", "radius": 0.5},
     "geometry": {"type": "Point", "coordinates": [10.05015, 54.30012]}})";
  if (!extra_feature.empty()) features += ",\n" + extra_feature;
  return "{\"type\": \"FeatureCollection\", \"features\": [" + features + "]}\n";
}

}  // namespace

TEST_CASE("GeoJSON in, GeoJSON out: weeds come back where they were, in the field's UTM zone", "[cli][geojson]") {
  const fs::path dir = fresh_folder();
  const auto field = write(dir, "field.geojson", small_geojson());
  const CommandRun r = run_rumex_command({"plan", field.string(), "--out", (dir / "out").string()});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("EPSG:32632"));
  const json plan = json::parse(read(dir / "out" / "plan.json"));
  CHECK(plan["crs"] == "EPSG:32632");
  CHECK(plan["geofence_breaches"].empty());
  CHECK(plan["obstacle_crossings"].empty());
  const json input = json::parse(read(field));
  const json output = json::parse(read(dir / "out" / "plan.geojson"));
  REQUIRE(output["type"] == "FeatureCollection");
  int weeds = 0, lines = 0;
  for (const auto& f : output["features"]) {
    if (f["geometry"]["type"] == "Point") {
      const int index = f["properties"]["index"];
      const auto& original = input["features"][index]["geometry"]["coordinates"];
      CHECK(f["geometry"]["coordinates"][0].get<double>() == Approx(original[0].get<double>()).margin(2e-8));
      CHECK(f["geometry"]["coordinates"][1].get<double>() == Approx(original[1].get<double>()).margin(2e-8));
      CHECK(f["properties"]["sequence"] == weeds);
      ++weeds;
    } else {
      CHECK(f["geometry"]["type"] == "LineString");
      CHECK(f["geometry"]["coordinates"].size() > 10);
      ++lines;
    }
  }
  CHECK(weeds == 4);
  CHECK(lines == 1);
  fs::remove_all(dir);
}

TEST_CASE("the geofence check reports a path that leaves the boundary", "[cli][geojson][geofence]") {
  const fs::path dir = fresh_folder();
  // A 3 m radius tour planned in the wide fence, then driven in a boundary
  // about 1 m around the same weeds: they are inside it, but the turns swing
  // out of it. (`rumex plan` refuses the tight field itself: no path of that
  // radius reaches its weeds.)
  const auto wide_field = write(dir, "wide.geojson", small_geojson());
  const CommandRun planned =
      run_rumex_command({"plan", wide_field.string(), "--radius", "3", "--out", (dir / "plan").string(), "--quiet"});
  INFO(planned.err);
  REQUIRE(planned.code == 0);
  std::string text = small_geojson();
  const std::string wide = "[[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]]]";
  const std::string tight = "[[[10.04994, 54.29999], [10.05007, 54.29999], [10.05007, 54.30005], [10.04994, 54.30005], [10.04994, 54.29999]]]";
  text.replace(text.find(wide), wide.size(), tight);
  const auto field = write(dir, "field.geojson", text);
  // A second of simulated driving: the report is of the plan, not of the drive.
  const CommandRun r = run_rumex_command({"simulate", (dir / "plan" / "tour.csv").string(), "--field", field.string(),
                                          "--radius", "3", "--max-time", "1", "--out", (dir / "out").string(), "--quiet"});
  INFO(r.out << r.err);
  REQUIRE((r.code == 0 || r.code == 3));
  CHECK_THAT(r.out, Catch::Contains("crosses the boundary"));
  const json metrics = json::parse(read(dir / "out" / "metrics.json"));
  CHECK(metrics["geofence_breaches"].get<int>() > 0);
  fs::remove_all(dir);
}

TEST_CASE("bad fields and options: one line naming what is wrong, non-zero exit, no output", "[cli][errors]") {
  const fs::path dir = fresh_folder();
  const std::string out = (dir / "out").string();
  struct Case {
    std::string name, file, text;
    std::vector<std::string> extra;
    std::string message;
  };
  const std::string point = R"({"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [10.05, 54.3]}})";
  const std::vector<Case> cases = {
      {"GeoJSON syntax", "f.geojson", "{\"type\": \"FeatureCollection\",\n \"features\": [\n oops]}", {}, "f.geojson:3: not valid JSON"},
      {"not a collection", "f.geojson", R"({"type": "Feature"})", {}, "not a GeoJSON FeatureCollection"},
      {"latitude out of range", "f.geojson",
       R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [10, 95]}}]})",
       {}, "feature 0: [10, 95] is not a WGS84 longitude/latitude"},
      {"obstacle without radius", "f.geojson",
       small_geojson(R"({"type": "Feature", "properties": {"role": "obstacle", "name": "post"}, "geometry": {"type": "Point", "coordinates": [10.0501, 54.3001]}})"),
       {}, "feature 6 (post): a Point obstacle needs a \"radius\""},
      {"unknown geometry", "f.geojson",
       small_geojson(R"({"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[10, 54], [10.1, 54]]}})"),
       {}, "feature 6: a LineString with role \"weed\" is not understood"},
      {"duplicate weed", "f.geojson", small_geojson(point), {}, "feature 6: duplicate weed, the same position as feature 0"},
      {"one weed", "f.geojson", "{\"type\": \"FeatureCollection\", \"features\": [" + point + "]}", {}, "at least 2 weeds"},
      {"unknown extension", "f.txt", "x,y\n0,0\n1,1\n", {}, "unknown field format '.txt'"},
      {"CSV with NaN", "f.csv", "x,y\n0,0\n1,nan\n", {}, "f.csv:3: y is not finite"},
      {"radius below r_min", "f.csv", "x,y\n0,0\n3,1\n", {"--radius", "0.4"},
       "--radius 0.4 m is tighter than the robot's minimum turning radius 0.5 m (model unicycle)"},
      {"radius below --r-min", "f.csv", "x,y\n0,0\n3,1\n", {"--radius", "0.6", "--r-min", "0.7"},
       "--radius 0.6 m is tighter than the robot's minimum turning radius 0.7 m (--r-min)"},
      {"non-positive radius", "f.csv", "x,y\n0,0\n3,1\n", {"--radius", "-1"}, "--radius: must be within [0.01, 100] m, got -1"},
      {"K below 1", "f.csv", "x,y\n0,0\n3,1\n", {"--headings", "0"}, "--headings"},
      {"unknown option", "f.csv", "x,y\n0,0\n3,1\n", {"--warp-drive"}, "warp-drive"},
  };
  for (const auto& c : cases) {
    SECTION(c.name) {
      const auto field = write(dir, c.file, c.text);
      std::vector<std::string> args{"run", field.string(), "--out", out, "--quiet"};
      args.insert(args.end(), c.extra.begin(), c.extra.end());
      const CommandRun r = run_rumex_command(args);
      INFO("stderr: " << r.err);
      CHECK(r.code != 0);
      CHECK_THAT(r.err, Catch::Contains(c.message));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(out));
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("a start pose inside an obstacle is refused before anything is written", "[cli][errors]") {
  const fs::path dir = fresh_folder();
  const auto field = write(dir, "field.geojson", small_geojson());
  // The local frame: the field's UTM zone, origin at the weeds' mean position.
  const rumex::geo::LocalFrame frame({(10.05 + 10.05005 + 10.05001 + 10.04996) / 4, (54.3 + 54.30002 * 2 + 54.30004) / 4});
  const rumex::geo::Metric stone = frame.to_local({10.05015, 54.30012});
  const CommandRun r = run_rumex_command({"run", field.string(), "--out", (dir / "out").string(), "--quiet", "--start",
                                          fmt::format("{},{},0", stone.x_m + 0.1, stone.y_m)});
  INFO("stderr: " << r.err);
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Catch::Contains("start pose") && Catch::Contains("is inside obstacle stone"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("rumex run --open: an open path from the start pose, driven from there", "[cli][run][open]") {
  const fs::path dir = fresh_folder();
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", (dir / "out").string(), "--quiet",
                                          "--open", "--start", "-1,-1,0", "--method", "coupled"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const json plan = json::parse(read(dir / "out" / "plan.json"));
  const json metrics = json::parse(read(dir / "out" / "metrics.json"));
  CHECK(plan["closed"] == false);
  // The path as driven is the path as planned: lead-in from the start, no closing edge.
  CHECK(metrics["drive_length_m"].get<double>() == Approx(plan["length_m"].get<double>()).epsilon(1e-12));
  CHECK(metrics["weeds_reached"] == 12);
  CHECK(metrics["constraint_violations"] == 0);
  const auto log = csv_rows(dir / "out" / "log.csv");
  CHECK(std::stod(log.front().at("x")) == -1.0);
  CHECK(std::stod(log.front().at("y")) == -1.0);
  const CommandRun no_start = run_rumex_command({"plan", kSmallField.string(), "--out", (dir / "x").string(), "--open"});
  CHECK(no_start.code != 0);
  CHECK_THAT(no_start.err, Catch::Contains("--open needs --start"));
  CHECK_FALSE(fs::exists(dir / "x"));
  fs::remove_all(dir);
}

TEST_CASE("a run that falls short says why on stderr, one line, and exits 3 with its files written", "[cli][run]") {
  const fs::path dir = fresh_folder();
  // Five simulated seconds: the first weeds at most.
  const CommandRun r = run_rumex_command(
      {"run", kSmallField.string(), "--max-time", "5", "--time-budget", "0", "--out", (dir / "out").string(), "--quiet"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 3);
  const json m = json::parse(read(dir / "out" / "metrics.json"));
  const int reached = m["weeds_reached"].get<int>();
  REQUIRE(reached < 12);
  CHECK(r.err == fmt::format("rumex: exit 3: {} of 12 weeds not reached within tolerance\n", 12 - reached));

  // A field known in part also names the time limit: it must end on its last weed.
  const CommandRun live = run_rumex_command({"run", kSmallField.string(), "--known-fraction", "0.5", "--max-time", "5",
                                             "--time-budget", "0", "--out", (dir / "live").string(), "--quiet"});
  INFO(live.out << live.err);
  REQUIRE(live.code == 3);
  CHECK_THAT(live.err, Catch::StartsWith("rumex: exit 3: ") && Catch::EndsWith("; stopped at the time limit\n"));
  CHECK(std::count(live.err.begin(), live.err.end(), '\n') == 1);
  fs::remove_all(dir);
}
