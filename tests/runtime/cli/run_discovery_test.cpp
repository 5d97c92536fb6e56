// `rumex run --known-fraction`: a field known in part, driven with weeds
// found on the way; its re-planning log agrees with its metrics, and bad
// discovery options are refused before anything is written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../../support/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace rumex::test;
using nlohmann::json;

namespace {

const fs::path kSmallField = fs::path(RUMEX_SOURCE_DIR) / "data" / "small_field.csv";

}  // namespace

TEST_CASE("rumex run on a field known in part: weeds found on the way treated, false ones dropped, a log of both",
          "[cli][run][live]") {
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", out.string(), "--quiet",
                                          "--known-fraction", "0.6", "--false-detections", "0.2", "--sensor-range",
                                          "3", "--discovery-seed", "4", "--time-budget", "0"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("violations: none"));
  for (const char* name : {"replan.csv", "metrics.json", "log.csv", "map.svg"}) {
    INFO(name);
    CHECK(fs::exists(out / name));
  }
  const json m = json::parse(read(out / "metrics.json"));
  CHECK(m["weeds_total"] == 12);
  CHECK(m["weeds_on_map"] == 7);
  CHECK(m["false_on_map"] == 2);
  CHECK(m["weeds_hidden"] == 5);
  CHECK(m["false_visited"] == 0);
  CHECK(m["weeds_reached"].get<int>() == 12 - m["weeds_never_seen"].get<int>());
  CHECK(m["weeds_not_visited"] == 0);
  CHECK(m["solver_failures"] == 0);
  CHECK(m["constraint_violations"] == 0);
  // The closed loop's own report, as for a field known from the start:
  // what it recovered from, and where its time went.
  CHECK(m["weeds_missed"] == 0);
  CHECK(m["trouble"]["solves_failed"] == 0);
  CHECK(m["trouble"]["retries"].get<int>() >= 0);
  const json& time = m["time"];
  const double phases_s = time["driving_s"].get<double>() + time["stopping_s"].get<double>() +
                          time["dwelling_s"].get<double>();
  CHECK(phases_s == Approx(time["mission_s"].get<double>()).margin(0.11));
  CHECK(time["dwelling_s"].get<double>() >= 1.0 * m["weeds_reached"].get<int>() - 1e-6);  // the default 1 s dwell
  CHECK(time["weeds_per_hour"].get<double>() ==
        Approx(m["weeds_reached"].get<int>() * 3600.0 / time["mission_s"].get<double>()));
  CHECK_FALSE(time.contains("floor_s"));  // the segments changed as it drove
  CHECK_THAT(r.out, Catch::Contains("weeds per hour"));
  // No background search: every step that solved had the machine alone.
  CHECK(m["steps_beside_search"]["steps"] == 0);
  CHECK(m["steps_without_search"]["steps"].get<int>() > 0);
  CHECK_THAT(r.out, !Catch::Contains("beside the background search"));

  // The log: one line per event; the additions are the hidden weeds seen,
  // each treated afterwards, and each false weed dropped, never treated.
  std::istringstream log(read(out / "replan.csv"));
  std::string line;
  std::getline(log, line);
  CHECK(line == "t_s,event,weed_id,input_weed,latency_ms,length_before_m,length_after_m");
  std::set<std::string> added, treated, dropped;
  while (std::getline(log, line)) {
    std::stringstream cells(line);
    std::string t, event, id, weed;
    std::getline(cells, t, ','), std::getline(cells, event, ','), std::getline(cells, id, ','), std::getline(cells, weed, ',');
    if (event == "added") added.insert(weed);
    if (event == "treated") treated.insert(weed);
    if (event == "dropped") {
      CHECK(weed == "false");
      dropped.insert(id);
    }
  }
  CHECK(static_cast<int>(added.size()) == m["weeds_added"].get<int>());
  CHECK(static_cast<int>(added.size()) == 5 - m["weeds_never_seen"].get<int>());
  for (const std::string& w : added) CHECK(treated.count(w) == 1);
  CHECK(treated.count("false") == 0);
  CHECK(dropped.size() == 2);
  fs::remove_all(dir);
}

TEST_CASE("rumex run --improve-every 2: legs with and without the background search, their control steps compared",
          "[cli][run][live]") {
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", out.string(), "--quiet",
                                          "--known-fraction", "0.6", "--discovery-seed", "4", "--time-budget", "0",
                                          "--improve-rounds", "5", "--improve-every", "2"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const json m = json::parse(read(out / "metrics.json"));
  CHECK(m["weeds_reached"].get<int>() == 12 - m["weeds_never_seen"].get<int>());
  // The two halves split the steps that solved (log.csv's rows with
  // iterations); the legs from the second weed on, where no search starts,
  // are among those without one.
  int solving = 0;
  for (const auto& row : csv_rows(out / "log.csv")) solving += std::stoi(row.at("iterations")) > 0;
  const json &beside = m["steps_beside_search"], &without = m["steps_without_search"];
  CHECK(beside["steps"].get<int>() + without["steps"].get<int>() == solving);
  CHECK(without["steps"].get<int>() > 0);
  CHECK(without["p99_ms"].get<double>() >= without["median_ms"].get<double>());
  CHECK(without["median_ms"].get<double>() > 0.0);
  CHECK_THAT(r.out, Catch::Contains("beside the background search"));
  fs::remove_all(dir);
}

TEST_CASE("a live run stopped at its time limit counts the weeds it knew of and never visited", "[cli][run][live]") {
  // The tour takes about 70 s; stopped at 30 s, the weeds still ahead are
  // neither reached, nor missed, nor never seen.
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", out.string(), "--quiet",
                                          "--known-fraction", "0.6", "--discovery-seed", "4", "--time-budget", "0",
                                          "--max-time", "30"});
  INFO(r.out << r.err);
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("stopped at the time limit"));
  const json m = json::parse(read(out / "metrics.json"));
  CHECK_FALSE(m["finished"].get<bool>());
  const int not_visited = m["weeds_not_visited"].get<int>();
  CHECK(not_visited > 0);
  CHECK(m["weeds_reached"].get<int>() + m["weeds_missed"].get<int>() + m["weeds_never_seen"].get<int>() + not_visited ==
        12);
  CHECK_THAT(r.out, Catch::Contains("known but not visited"));
  fs::remove_all(dir);
}

TEST_CASE("a map of the first weed alone: the rest found on the way", "[cli][run][live]") {
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  const CommandRun r = run_rumex_command({"run", kSmallField.string(), "--out", out.string(), "--quiet",
                                          "--known-fraction", "0.01", "--time-budget", "0"});
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const json m = json::parse(read(out / "metrics.json"));
  CHECK(m["weeds_on_map"] == 1);
  CHECK(m["weeds_added"].get<int>() == 11 - m["weeds_never_seen"].get<int>());
  CHECK(m["weeds_reached"].get<int>() == 12 - m["weeds_never_seen"].get<int>());
  fs::remove_all(dir);
}

TEST_CASE("rumex run with --explore: after the tour the robot looks at what its camera never saw, and treats the weeds there",
          "[cli][run][live][exploration]") {
  // A map of a third of the small field: two weeds lie where the tour never
  // points the 3 m camera.
  const fs::path dir = fresh_folder();
  auto run = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{"run", kSmallField.string(), "--out", (dir / name).string(), "--quiet",
                                  "--known-fraction", "0.3", "--time-budget", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandRun r = run_rumex_command(args);
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    return json::parse(read(dir / name / "metrics.json"));
  };
  const json tour_only = run("tour", {});
  REQUIRE(tour_only["weeds_never_seen"].get<int>() > 0);
  CHECK(tour_only["field_seen_fraction"].get<double>() < 1.0);
  CHECK(tour_only["explored_m"] == 0.0);
  const json explored = run("explored", {"--explore"});
  CHECK(explored["weeds_never_seen"] == 0);
  CHECK(explored["weeds_reached"] == 12);
  CHECK(explored["field_seen_fraction"] == 1.0);
  CHECK(explored["explored_m"].get<double>() > 0.0);
  CHECK(explored["exploration_legs"].get<int>() > 0);
  CHECK(explored["solver_failures"] == 0);
  // A budget of nothing: the tour's drive, to the tenth of a metre.
  const json none = run("none", {"--explore", "--explore-budget", "0"});
  CHECK(none["driven_length_m"].get<double>() == Approx(tour_only["driven_length_m"].get<double>()).margin(0.05));
  CHECK(none["weeds_never_seen"] == tour_only["weeds_never_seen"]);
  fs::remove_all(dir);
}

TEST_CASE("bad discovery options: one line naming the option, non-zero exit, no output", "[cli][errors][live]") {
  const fs::path dir = fresh_folder();
  const std::string out = (dir / "out").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--known-fraction", "0"}, "--known-fraction: must be within [0.01, 1]"},
      {{"--known-fraction", "nan"}, "--known-fraction: must be finite"},
      {{"--known-fraction", "1.5"}, "--known-fraction"},
      {{"--sensor-range", "-3"}, "--sensor-range"},
      {{"--field-of-view", "0"}, "--field-of-view"},
      {{"--false-detections", "inf"}, "--false-detections"},
      {{"--improve-rounds", "-1"}, "--improve-rounds"},
      {{"--known-fraction", "0.5", "--improve-rounds", "20000"}, "--improve-rounds: must be within [0, 10000]"},
      {{"--improve-rounds", "5"}, "--improve-rounds: only with a field known in part"},
      {{"--known-fraction", "0.5", "--improve-rounds", "5", "--improve-every", "0"},
       "--improve-every: must be within [1, 100000] weeds"},
      {{"--known-fraction", "0.5", "--improve-every", "2"}, "--improve-every: only with --improve-rounds above 0"},
      {{"--known-fraction", "0.5", "--improve-rounds", "0", "--improve-every", "2"},
       "--improve-every: only with --improve-rounds above 0"},
      {{"--explore"}, "--explore: only with a field known in part"},
      {{"--sensor-range", "5"}, "--sensor-range: only with a field known in part"},
      {{"--field-of-view", "90"}, "--field-of-view: only with a field known in part"},
      {{"--discovery-seed", "7"}, "--discovery-seed: only with a field known in part"},
      {{"--known-fraction", "0.5", "--explore-budget", "10"}, "--explore-budget requires --explore"},
      {{"--known-fraction", "0.5", "--explore", "--explore-budget", "-1"}, "--explore-budget: must be within"},
      {{"--known-fraction", "0.5", "--closed"}, "--closed: a field known in part"},
      {{"--known-fraction", "0.5", "--method", "decoupled"}, "--method decoupled: a field known in part"},
  };
  for (const auto& [extra, message] : cases) {
    std::string name;
    for (const std::string& word : extra) name += word + " ";
    SECTION(name) {
      std::vector<std::string> args{"run", kSmallField.string(), "--out", out, "--quiet"};
      args.insert(args.end(), extra.begin(), extra.end());
      const CommandRun r = run_rumex_command(args);
      INFO("stderr: " << r.err);
      CHECK(r.code != 0);
      CHECK_THAT(r.err, Catch::Contains(message));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_FALSE(fs::exists(out));
    }
  }
  fs::remove_all(dir);
}
