// Bad input of every kind, one row each: rumex exits non-zero with one line
// that names the file and line or feature, or the option, and the output
// folder of an earlier run is left exactly as it was.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

#include "../../support/cli_runner.hpp"
#include "output_folder.hpp"

namespace fs = std::filesystem;
using namespace rumex::test;

namespace {

const std::string kCsv = "x,y\n0,0\n3,1\n1,3\n";

// Weeds a..d about 3 m apart near 10.05 E, 54.30 N, a fence around them and a
// stone; `extra` features are appended (feature 6 onwards).
std::string geojson(const std::string& extra = "", const std::string& boundary = "") {
  const std::string fence =
      boundary.empty()
          ? "[[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]]]"
          : boundary;
  std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [10.05000, 54.30000]}},
    {"type": "Feature", "properties": {"name": "b"}, "geometry": {"type": "Point", "coordinates": [10.05005, 54.30002]}},
    {"type": "Feature", "properties": {"name": "c"}, "geometry": {"type": "Point", "coordinates": [10.05001, 54.30004]}},
    {"type": "Feature", "properties": {"name": "d"}, "geometry": {"type": "Point", "coordinates": [10.04996, 54.30002]}},
    {"type": "Feature", "properties": {"role": "boundary"}, "geometry": {"type": "Polygon", "coordinates": )" +
                     fence + R"(}},
    {"type": "Feature", "properties": {"role": "obstacle", "name": "stone", "radius": 0.5},
     "geometry": {"type": "Point", "coordinates": [10.05015, 54.30012]}})";
  if (!extra.empty()) text += ",\n    " + extra;
  return text + "]}\n";
}

std::string obstacle_polygon(const std::string& name, const std::string& rings) {
  return R"({"type": "Feature", "properties": {"role": "obstacle", "name": ")" + name +
         R"("}, "geometry": {"type": "Polygon", "coordinates": )" + rings + "}}";
}

const std::string kSquare =  // 4 m by 4 m, south-west of the weeds, clear of them
    "[[10.04985, 54.29992], [10.04990, 54.29992], [10.04990, 54.29995], [10.04985, 54.29995], [10.04985, 54.29992]]";
// The fence of geojson() with a notch 1 m wide and 3 m deep in its east side:
// at --radius 0.55 the robot needs 1.9 m to turn round.
const std::string kNotchedFence =
    "[[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.2999955], [10.0502462, 54.2999955], "
    "[10.0502462, 54.3000045], [10.05020, 54.3000045], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]]]";
const std::string kWeedInNotch =
    R"({"type": "Feature", "properties": {"name": "in the notch"}, "geometry": {"type": "Point", "coordinates": [10.050237, 54.30000]}})";
// Weeds b, c and d moved north of the fence: a is left alone.
std::string geojson_with_one_weed_inside() {
  std::string text = geojson();
  for (const std::string lat : {"54.30002]", "54.30004]"})
    for (auto at = text.find(lat); at != std::string::npos; at = text.find(lat)) text.replace(at, lat.size(), "54.30030]");
  return text;
}
const std::string kAroundA =  // a square around weed a
    "[[10.04999, 54.29999], [10.05001, 54.29999], [10.05001, 54.30001], [10.04999, 54.30001], [10.04999, 54.29999]]";

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) files[entry.path().filename().string()] = read(entry.path());
  return files;
}

struct Case {
  std::string name;
  std::string file, text;          // the input file written for the case
  std::vector<std::string> args;   // FILE stands for the input file's path
  std::string message;             // a part of the one line on stderr
};

const std::string kMegaCell(1 << 20, '7');

const std::vector<Case> kCases = {
    // CSV fields
    {"a coordinate of 1e150", "f.csv", "x,y\n0,0\n1e150,0\n", {"plan", "FILE"}, "f.csv:3: (1e+150, 0) lies beyond 1e+07 m"},
    {"a coordinate whose square overflows", "f.csv", "x,y\n0,0\n1e155,1\n0,1e155\n", {"plan", "FILE"}, "f.csv:3:"},
    {"a megabyte cell, echoed cut to 40 characters", "f.csv", "x,y\n0,0\n1,x" + kMegaCell + "\n", {"plan", "FILE"},
     "f.csv:3: y = 'x777777777777777777777777777777777777777...' is not a number"},
    {"a field 20 km wide", "f.csv", "x,y\n0,0\n3,1\n20000,0\n", {"plan", "FILE"},
     "f.csv: weed 2 (line 4) at (20000.0, 0.0) m makes the field 20.0 km by 0.0 km"},
    {"a GeoJSON field from the equator to the pole", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"name": "north"}, "geometry": {"type": "Point", "coordinates": [10.05, 80]}})"),
     {"plan", "FILE"}, "f.geojson: weed 4 (feature 6 (north)) at"},
    {"a non-number", "f.csv", "x,y\n0,0\n1,abc\n", {"plan", "FILE"}, "f.csv:3: y = 'abc' is not a number"},
    {"infinity", "f.csv", "x,y\n0,0\ninf,1\n", {"plan", "FILE"}, "f.csv:3: x is not finite"},
    // GeoJSON: syntax and types
    {"a JSON number beyond a double", "f.geojson", "{\"type\": \"FeatureCollection\",\n \"features\": [\n 1e400]}", {"plan", "FILE"},
     "f.geojson:3: not valid JSON"},
    {"a numeric geometry type", "f.geojson",
     geojson(R"({"type": "Feature", "geometry": {"type": 7, "coordinates": [10.05, 54.3]}})"), {"plan", "FILE"},
     "f.geojson: feature 6: geometry: \"type\" must be a string, not number"},
    {"a numeric collection type", "f.geojson", R"({"type": 1, "features": []})", {"plan", "FILE"},
     "f.geojson: \"type\" must be a string"},
    {"a role that is not a string", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"role": ["weed"]}, "geometry": {"type": "Point", "coordinates": [10.05, 54.3001]}})"),
     {"plan", "FILE"}, "f.geojson: feature 6: \"role\" must be a string, not array"},
    {"a megabyte name, echoed cut", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"name": ")" + kMegaCell + R"("}, "geometry": {"type": "Point", "coordinates": [10.05, 95]}})"),
     {"plan", "FILE"}, "f.geojson: feature 6 (7777777777777777777777777777777777777777...): [10.05, 95]"},
    {"a point obstacle with an absurd radius", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"role": "obstacle", "name": "moon", "radius": 1e300}, "geometry": {"type": "Point", "coordinates": [10.06, 54.3]}})"),
     {"plan", "FILE"}, "feature 6 (moon): the obstacle's radius must be within (0, 1000] m"},
    {"a weed 5 degrees of longitude from the others", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"name": "far"}, "geometry": {"type": "Point", "coordinates": [15.05, 54.3]}})"),
     {"plan", "FILE"}, "f.geojson: feature 6 (far): longitude 15.05 is 4.0 degrees from the weeds' centre"},
    // GeoJSON: the fence
    {"a self-intersecting fence (a bow tie)", "f.geojson",
     geojson("", "[[[10.04980, 54.29990], [10.05020, 54.30015], [10.05020, 54.29990], [10.04980, 54.30015], [10.04980, 54.29990]]]"),
     {"plan", "FILE"}, "f.geojson: feature 4: the boundary is not simple: edges 0 and 2 cross or touch"},
    {"a fence with a hole", "f.geojson", geojson("", std::string("[[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]], ").append(kSquare).append("]")),
     {"plan", "FILE"}, "f.geojson: feature 4: a Polygon with 1 hole(s): holes are not supported"},
    {"a fence of two distinct corners", "f.geojson",
     geojson("", "[[[10.04980, 54.29990], [10.05020, 54.30015], [10.05020, 54.30015], [10.04980, 54.29990]]]"),
     {"plan", "FILE"}, "f.geojson: feature 4: the boundary needs at least 3 distinct corners, found 2"},
    {"a fence of a square millimetre", "f.geojson",
     geojson("", "[[[10.05, 54.3], [10.05000001, 54.3], [10.05000001, 54.30000001], [10.05, 54.30000001], [10.05, 54.3]]]"),
     {"plan", "FILE"}, "f.geojson: feature 4: the boundary encloses"},
    {"a fence whose corners are on one line", "f.geojson",
     geojson("", "[[[10.04980, 54.29990], [10.05000, 54.29990], [10.05020, 54.29990], [10.04980, 54.29990]]]"),
     {"plan", "FILE"}, "f.geojson: feature 4: the boundary "},  // not simple, or no area: rounding decides
    {"a fence that folds back on itself", "f.geojson",
     geojson("", "[[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.30015], [10.05020, 54.30005], [10.04980, 54.30015], [10.04980, 54.29990]]]"),
     {"plan", "FILE"}, "f.geojson: feature 4: the boundary is not simple"},
    {"a weed outside the fence", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"name": "stray"}, "geometry": {"type": "Point", "coordinates": [10.0503, 54.3]}})"),
     {"plan", "FILE"}, "f.geojson: weed 4 (feature 6 (stray)) lies outside the boundary"},
    {"a weed inside the fence but closer to it than the robot's radius", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"name": "by the fence"}, "geometry": {"type": "Point", "coordinates": [10.049802, 54.30000]}})"),
     {"plan", "FILE"},
     "f.geojson: weed 4 (feature 6 (by the fence)) lies closer to the boundary than the robot's radius 0.3 m"},
    // GeoJSON: obstacles
    {"a self-intersecting obstacle", "f.geojson",
     geojson(obstacle_polygon("pond", "[[[10.04985, 54.29992], [10.04990, 54.29995], [10.04990, 54.29992], [10.04985, 54.29995], [10.04985, 54.29992]]]")),
     {"plan", "FILE"}, "f.geojson: feature 6 (pond): the obstacle is not simple"},
    {"an obstacle with a hole", "f.geojson", geojson(obstacle_polygon("pond", "[" + kSquare + ", " + kSquare + "]")),
     {"plan", "FILE"}, "f.geojson: feature 6 (pond): a Polygon with 1 hole(s)"},
    {"an obstacle of two corners", "f.geojson",
     geojson(obstacle_polygon("pole", "[[[10.04985, 54.29992], [10.04990, 54.29992], [10.04985, 54.29992]]]")),
     {"plan", "FILE"}, "f.geojson: feature 6 (pole): the obstacle needs at least 3 distinct corners"},
    {"a weed inside a polygon obstacle", "f.geojson", geojson(obstacle_polygon("shed", "[" + kAroundA + "]")),
     {"plan", "FILE"}, "f.geojson: weed 0 (feature 0 (a)) lies within obstacle shed or the robot's radius 0.3 m of it"},
    {"a weed within the robot's radius of a circle obstacle", "f.geojson",
     geojson(R"({"type": "Feature", "properties": {"role": "obstacle", "name": "post", "radius": 0.1}, "geometry": {"type": "Point", "coordinates": [10.050055, 54.30002]}})"),
     {"plan", "FILE"}, "f.geojson: weed 1 (feature 1 (b)) lies within obstacle post"},
    // GeoJSON: weeds no forward path reaches (--skip-unreachable plans the rest)
    {"a weed at the end of a notch too narrow to turn in", "f.geojson", geojson(kWeedInNotch, kNotchedFence),
     {"plan", "FILE"},
     "f.geojson: weed 4 (feature 6 (in the notch)): no forward path with turning radius 0.55 m goes there and back out"
     ": the robot cannot visit it (--skip-unreachable plans the rest)"},
    {"a weed at the end of a notch too narrow to turn in (run)", "f.geojson", geojson(kWeedInNotch, kNotchedFence),
     {"run", "FILE"}, "f.geojson: weed 4 (feature 6 (in the notch)): no forward path with turning radius 0.55 m"},
    {"--skip-unreachable leaving fewer than 2 weeds", "f.geojson", geojson_with_one_weed_inside(),
     {"plan", "FILE", "--skip-unreachable"},
     "f.geojson: 1 of 4 weeds left after skipping weeds 1 (feature 1 (b)), 2 (feature 2 (c)), 3 (feature 3 (d)): "
     "outside the boundary: a tour needs at least 2"},
    // tour.csv for simulate
    {"a tour heading of 1e300", "tour.csv", "index,x,y,heading\n0,0,0,1e300\n1,3,1,0\n2,1,3,0\n",
     {"simulate", "FILE", "--field", "FIELD"}, "tour.csv:2: heading 1e+300 rad is beyond one turn"},
    {"a tour heading in degrees", "tour.csv", "index,x,y,heading\n0,0,0,0\n1,3,1,90\n2,1,3,0\n",
     {"simulate", "FILE", "--field", "FIELD"}, "tour.csv:3: heading 90 rad"},
    // planner options
    {"--radius 1e300", "f.csv", kCsv, {"plan", "FILE", "--radius", "1e300"}, "--radius: must be within [0.01, 100] m, got 1e300"},
    {"--radius 1e-300", "f.csv", kCsv, {"plan", "FILE", "--radius", "1e-300"}, "--radius: must be within [0.01, 100] m"},
    {"--radius 1e999 (beyond a double)", "f.csv", kCsv, {"plan", "FILE", "--radius", "1e999"}, "--radius: must be within"},
    {"--headings 1e300", "f.csv", kCsv, {"plan", "FILE", "--headings", "1e300"}, "--headings: must be within [1, 360]"},
    {"--rounds -1", "f.csv", kCsv, {"plan", "FILE", "--rounds", "-1"}, "--rounds: must be within [0, 1e+07]"},
    {"--removal-rounds -2", "f.csv", kCsv, {"plan", "FILE", "--removal-rounds", "-2"}, "--removal-rounds: must be within"},
    {"--population -1", "f.csv", kCsv, {"plan", "FILE", "--population", "-1"}, "--population: must be within"},
    {"--generations 0", "f.csv", kCsv, {"plan", "FILE", "--generations", "0"}, "--generations: must be within"},
    {"--seed ''", "f.csv", kCsv, {"plan", "FILE", "--seed", ""}, "--seed: must be a whole number in [0, 2^64 - 1], got ''"},
    {"--seed -1", "f.csv", kCsv, {"plan", "FILE", "--seed", "-1"}, "--seed: must be a whole number"},
    {"--seed 2^64", "f.csv", kCsv, {"plan", "FILE", "--seed", "18446744073709551616"}, "--seed: must be a whole number"},
    {"--noise-seed 1.5", "f.csv", kCsv, {"run", "FILE", "--noise-seed", "1.5"}, "--noise-seed: must be a whole number"},
    {"--discovery-seed ''", "f.csv", kCsv, {"run", "FILE", "--known-fraction", "0.5", "--discovery-seed", ""},
     "--discovery-seed: must be a whole number"},
    {"--time-limit 1e300", "f.csv", kCsv, {"plan", "FILE", "--time-limit", "1e300"}, "--time-limit: must be within [0.001, 3600] s"},
    {"--time-limit nan", "f.csv", kCsv, {"plan", "FILE", "--time-limit", "nan"}, "--time-limit: must be finite"},
    {"--refine 100000", "f.csv", kCsv, {"plan", "FILE", "--refine", "100000"}, "--refine: must be within [0, 720]"},
    {"--robot-radius 1e300 (plan)", "f.csv", kCsv, {"plan", "FILE", "--robot-radius", "1e300"}, "--robot-radius: must be within [0, 10] m"},
    {"--start far from the field", "f.csv", kCsv, {"plan", "FILE", "--open", "--start", "1e6,1e6,0"},
     "--start 1000000,1000000: 1414209 m from the weeds of"},
    {"--start beyond the coordinate bound", "f.csv", kCsv, {"plan", "FILE", "--open", "--start", "1e300,0,0"},
     "--start: must be within [-1e+07, 1e+07] m"},
    {"--start with a NaN", "f.csv", kCsv, {"plan", "FILE", "--open", "--start", "nan,0,0"}, "--start: must be finite"},
    {"--start heading in degrees", "f.csv", kCsv, {"plan", "FILE", "--open", "--start", "0,0,90"},
     "--start: must be within [-6.28319, 6.28319] rad, got 90"},
    {"--start outside the fence", "f.geojson", geojson(), {"plan", "FILE", "--open", "--start", "-20,0,0"},
     "--start -20,0: outside the boundary of"},
    // drive options (run refuses them before planning)
    {"--max-time 1e300", "f.csv", kCsv, {"run", "FILE", "--max-time", "1e300"}, "--max-time: must be within [0, 1e+06] s"},
    {"--dwell 1e300", "f.csv", kCsv, {"run", "FILE", "--dwell", "1e300"}, "--dwell: must be within [0, 3600] s"},
    {"--r-min 0", "f.csv", kCsv, {"run", "FILE", "--r-min", "0"}, "--r-min: must be within [0.01, 100] m"},
    {"--Q 1e300,1,1", "f.csv", kCsv, {"run", "FILE", "--Q", "1e300,1,1"}, "--Q: must be within [0, 1e+06]"},
    {"--Q with two values", "f.csv", kCsv, {"run", "FILE", "--Q", "1,1"}, "--Q: model unicycle takes 3 values, got 2"},
    {"--du-max with one value", "f.csv", kCsv, {"run", "FILE", "--du-max", "0.05"}, "--du-max: model unicycle takes 2 values"},
    {"--R -1,1", "f.csv", kCsv, {"run", "FILE", "--R", "-1,1"}, "--R: must be within"},
    {"--q-s 1e300", "f.csv", kCsv, {"run", "FILE", "--q-s", "1e300"}, "--q-s: must be within [0, 1e+09]"},
    {"--fault of an unknown kind", "f.csv", kCsv, {"run", "FILE", "--fault", "meteor:10"},
     "--fault: unknown kind 'meteor' (one of dropout, non_finite"},
    {"--fault without a time", "f.csv", kCsv, {"run", "FILE", "--fault", "dropout"},
     "--fault: KIND:FROM_S[:DURATION_S[:JUMP_M]], got 'dropout'"},
    {"--fault lasting for ever", "f.csv", kCsv, {"run", "FILE", "--fault", "dropout:1:1e300"},
     "--fault: DURATION_S must be a number within [0, 3600], got '1e300'"},
    {"--fault slow_solver cut after half an iteration", "f.csv", kCsv, {"run", "FILE", "--fault", "slow_solver:0:10:2.5"},
     "--fault: ITERATIONS must be a whole number, got '2.5'"},
    {"--fault slow_solver cut after no iteration", "f.csv", kCsv, {"run", "FILE", "--fault", "slow_solver:0:10:0"},
     "--fault: ITERATIONS must be a number within [1, 1000], got '0'"},
    {"--model of a module that is no optimal-control problem", "f.csv", kCsv, {"run", "FILE", "--model", "hs071"},
     "--model: hs071 not in {"},
    {"--max-tries 0", "f.csv", kCsv, {"run", "FILE", "--max-tries", "0"}, "--max-tries: must be within [1, 100]"},
    {"--estimator of an unknown kind", "f.csv", kCsv, {"run", "FILE", "--estimator", "oracle"}, "--estimator"},
    {"--du-max 0,0.1", "f.csv", kCsv, {"run", "FILE", "--du-max", "0,0.1"}, "--du-max: must be within"},
    {"--terminal-tolerance 0,0.001", "f.csv", kCsv, {"run", "FILE", "--terminal-tolerance", "0,0.001"},
     "--terminal-tolerance: must be within [1e-06, 1] m, rad"},
    {"--tolerance 1e300", "f.csv", kCsv, {"run", "FILE", "--tolerance", "1e300"}, "--tolerance: must be within [0.0001, 1] m"},
    {"--process-noise 1e300", "f.csv", kCsv, {"run", "FILE", "--process-noise", "1e300"}, "--process-noise: must be within [0, 0.5]"},
    {"--measurement-noise -1", "f.csv", kCsv, {"run", "FILE", "--measurement-noise", "-1"}, "--measurement-noise: must be within"},
    {"--time-budget 1e300", "f.csv", kCsv, {"run", "FILE", "--time-budget", "1e300"}, "--time-budget: must be within [0, 10] s"},
    {"--robot-radius -1 (run)", "f.csv", kCsv, {"run", "FILE", "--robot-radius", "-1"}, "--robot-radius: must be within"},
    {"--radius 1e300 (simulate)", "tour.csv", "index,x,y,heading\n0,0,0,0\n1,3,1,0\n2,1,3,0\n",
     {"simulate", "FILE", "--field", "FIELD", "--radius", "1e300"}, "--radius: must be within"},
    {"--start far from the field (simulate)", "tour.csv", "index,x,y,heading\n0,0,0,0\n1,3,1,0\n2,1,3,0\n",
     {"simulate", "FILE", "--field", "FIELD", "--start", "1e6,1e6,0"}, "--start 1000000,1000000: 1414209 m from the weeds"},
};

}  // namespace

TEST_CASE("bad input: non-zero exit, one line naming the file and line or feature or the option, the earlier output untouched",
          "[cli][errors]") {
  CHECK(kCases.size() >= 40);
  for (const Case& c : kCases) {
    SECTION(c.name) {
      const fs::path dir = fresh_folder();
      const fs::path input = write(dir, c.file, c.text);
      const fs::path field = write(dir, "field.csv", kCsv);
      // An earlier run's output folder, as rumex leaves it.
      const fs::path out = dir / "out";
      fs::create_directory(out);
      write(out, rumex::cli::kOutputMarker, "earlier\n");
      write(out, "plan.json", "{\"earlier\": true}\n");
      const auto before = contents(out);
      std::vector<std::string> args;
      for (const std::string& a : c.args) args.push_back(a == "FILE" ? input.string() : a == "FIELD" ? field.string() : a);
      args.insert(args.end(), {"--out", out.string(), "--quiet"});
      const CommandRun r = run_rumex_command(args);
      INFO("stderr: " << r.err.substr(0, 400));
      CHECK(r.code != 0);
      CHECK_THAT(r.err, Catch::Contains(c.message));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK(r.err.size() < 400);
      CHECK(contents(out) == before);
      CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 3);  // no temporary left beside
      fs::remove_all(dir);
    }
  }
}
