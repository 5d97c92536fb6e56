// Weeds the robot cannot visit, left out with --skip-unreachable: the rest
// planned and driven, the files naming the input's weeds. (Without the
// option they are refused: bad_input_test.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "../../support/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace rumex::test;
using nlohmann::json;

namespace {

// Weeds a..d about 3 m apart near 10.05 E, 54.30 N inside a 26 m by 28 m
// fence with a stone; on the fence's east side a notch 1 m wide and 3 m deep
// (a turn round at --radius 0.55 takes 1.9 m); then the weeds the robot
// cannot visit: 4 at the end of the notch, 5 on the stone, 6 outside the fence.
const std::string kField = R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [10.05000, 54.30000]}},
  {"type": "Feature", "properties": {"name": "b"}, "geometry": {"type": "Point", "coordinates": [10.05005, 54.30002]}},
  {"type": "Feature", "properties": {"name": "c"}, "geometry": {"type": "Point", "coordinates": [10.05001, 54.30004]}},
  {"type": "Feature", "properties": {"name": "d"}, "geometry": {"type": "Point", "coordinates": [10.04996, 54.30002]}},
  {"type": "Feature", "properties": {"role": "boundary"}, "geometry": {"type": "Polygon", "coordinates":
    [[[10.04980, 54.29990], [10.05020, 54.29990], [10.05020, 54.2999955], [10.0502462, 54.2999955],
      [10.0502462, 54.3000045], [10.05020, 54.3000045], [10.05020, 54.30015], [10.04980, 54.30015], [10.04980, 54.29990]]]}},
  {"type": "Feature", "properties": {"role": "obstacle", "name": "stone", "radius": 0.5},
   "geometry": {"type": "Point", "coordinates": [10.05015, 54.30012]}},
  {"type": "Feature", "properties": {"name": "in the notch"}, "geometry": {"type": "Point", "coordinates": [10.050237, 54.30000]}},
  {"type": "Feature", "properties": {"name": "on the stone"}, "geometry": {"type": "Point", "coordinates": [10.05015, 54.30012]}},
  {"type": "Feature", "properties": {"name": "stray"}, "geometry": {"type": "Point", "coordinates": [10.0503, 54.3]}}]}
)";

std::set<int> tour_indices(const fs::path& tour_csv) {
  std::istringstream in(read(tour_csv));
  std::string line;
  std::getline(in, line);
  std::set<int> weeds;
  while (std::getline(in, line)) weeds.insert(std::stoi(line.substr(0, line.find(','))));
  return weeds;
}

}  // namespace

TEST_CASE("rumex plan --skip-unreachable plans the rest and lists the skipped weeds with their names and reasons",
          "[cli][plan][unreachable]") {
  const fs::path dir = fresh_folder();
  const fs::path field = write(dir, "field.geojson", kField);
  const CommandRun r =
      run_rumex_command({"plan", field.string(), "--skip-unreachable", "--out", (dir / "out").string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::StartsWith("rumex: skipped 3 of 7 weeds the robot cannot visit: weed 4 (feature 6 (in the "
                                      "notch)): no forward path"));
  CHECK_THAT(r.err, Catch::Contains("weed 5 (feature 7 (on the stone)): within obstacle stone"));
  CHECK_THAT(r.err, Catch::Contains("weed 6 (feature 8 (stray)): outside the boundary"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const json plan = json::parse(read(dir / "out" / "plan.json"));
  REQUIRE(plan["skipped"].size() == 3);
  CHECK(plan["skipped"][0]["index"] == 4);
  CHECK(plan["skipped"][0]["where"] == "feature 6 (in the notch)");
  CHECK(plan["skipped"][0]["reason"] == "no forward path with turning radius 0.55 m goes there and back out");
  CHECK(plan["skipped"][1]["where"] == "feature 7 (on the stone)");
  CHECK(plan["skipped"][2]["reason"] == "outside the boundary");
  CHECK(plan["weeds"] == 4);
  CHECK(tour_indices(dir / "out" / "tour.csv") == std::set<int>{0, 1, 2, 3});  // the input's indices
  fs::remove_all(dir);
}

TEST_CASE("rumex run --skip-unreachable drives the rest and counts no skipped weed as missed",
          "[cli][run][unreachable]") {
  const fs::path dir = fresh_folder();
  const fs::path field = write(dir, "field.geojson", kField);
  // No wall-time budget per solve: the outcome does not depend on the machine.
  const CommandRun r = run_rumex_command(
      {"run", field.string(), "--skip-unreachable", "--time-budget", "0", "--out", (dir / "out").string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json metrics = json::parse(read(dir / "out" / "metrics.json"));
  CHECK(metrics["weeds_total"] == 4);
  CHECK(metrics["weeds_reached"] == 4);
  CHECK(metrics["weeds_missed"] == 0);
  CHECK(metrics["weeds_skipped"] == 3);
  std::set<int> visited;
  for (const json& visit : metrics["visits"]) visited.insert(visit["weed"].get<int>());
  CHECK(visited == std::set<int>{0, 1, 2, 3});
  fs::remove_all(dir);
}
