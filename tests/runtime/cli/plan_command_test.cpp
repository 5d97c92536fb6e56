// `rumex plan` end to end: the files it writes agree with each other, and bad
// input gets one clear line, a non-zero exit and no output folder.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "../../support/cli_runner.hpp"

namespace fs = std::filesystem;
using rumex::test::fresh_folder;
using rumex::test::write;
using Run = rumex::test::CommandRun;
using rumex::test::run_rumex_command;

TEST_CASE("rumex plan writes a tour and a plan that agree with each other", "[cli][plan]") {
  const fs::path dir = fresh_folder();
  const auto field = write(dir, "field.csv", "x,y\n0,0\n1,2\n3,1\n2,3\n0.5,1.5\n4,4\n");
  const Run r = run_rumex_command({"plan", field.string(), "--radius", "0.5", "--headings", "8", "--out", (dir / "out").string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::ifstream tour(dir / "out" / "tour.csv");
  std::string line;
  std::getline(tour, line);
  CHECK(line == "index,x,y,heading");
  std::vector<rumex::dtsp::Weed> weeds{{0, 0}, {1, 2}, {3, 1}, {2, 3}, {0.5, 1.5}, {4, 4}};
  std::vector<int> order;
  std::vector<double> headings;
  while (std::getline(tour, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    int index;
    double x, y, h;
    fields >> index >> x >> y >> h;
    CHECK(x == weeds[index].x_m);
    CHECK(y == weeds[index].y_m);
    order.push_back(index);
    headings.push_back(h);
  }
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == std::vector<int>{0, 1, 2, 3, 4, 5});  // every weed once
  const auto plan = nlohmann::json::parse(std::ifstream(dir / "out" / "plan.json"));
  CHECK(plan["method"] == "coupled");
  CHECK(plan["closed"] == true);
  // Anyone can recompute the length from the written poses.
  CHECK(plan["length_m"].get<double>() ==
        Approx(rumex::dtsp::dubins_tour_length(weeds, order, headings, 0.5)).epsilon(1e-12));
  CHECK(plan["lower_bound_m"].get<double>() <= plan["euclidean_tour_m"].get<double>() + 1e-9);
  CHECK(plan["euclidean_tour_m"].get<double>() <= plan["length_m"].get<double>());
  // The turning bound: of tours at the K headings, which the search's plan
  // is one of (the refined plan, at finer headings, need not be).
  const double turning = plan["turning_bound_m"].get<double>(), search = plan["search_length_m"].get<double>();
  CHECK(turning >= plan["lower_bound_m"].get<double>());
  CHECK(turning <= search);
  CHECK(plan["search_ratio_to_turning_bound"].get<double>() == Approx(search / turning));
  CHECK(plan["length_m"].get<double>() <= search + 1e-9);  // the refinement never lengthens it
  CHECK_THAT(r.out, Catch::Contains("turning, K=8"));
  // Where the time went, phase by phase in the order they ran: the limit
  // bounds all of them, not only the search.
  std::vector<std::string> phases;
  double total_s = 0.0;
  for (const auto& phase : plan["phase_seconds"]) {
    // ("planner": what the planner's own phases leave over, listed when a
    // millisecond or more, which depends on the machine)
    if (phase["phase"] != "planner") phases.push_back(phase["phase"].get<std::string>());
    CHECK(phase["seconds"].get<double>() >= 0.0);
    total_s += phase["seconds"].get<double>();
  }
  CHECK(phases == std::vector<std::string>{"read field", "reachability", "Euclidean tour", "lower bound",
                                           "neighbour lists", "Dubins costs", "first local search", "search",
                                           "turning bound", "refine headings", "tour and detours",
                                           "fence and obstacle checks",
                                           "files and figures"});
  CHECK(total_s > 0.0);
  CHECK(plan["time_limit_s"].get<double>() == 20.0);  // the default
  fs::remove_all(dir);
}

TEST_CASE("rumex plan --method exact writes the optimum, never longer than the coupled plan", "[cli][plan][exact]") {
  const fs::path dir = fresh_folder();
  const auto field = write(dir, "field.csv", "x,y\n0,0\n1,2\n3,1\n2,3\n0.5,1.5\n4,4\n");
  auto plan_with = [&](const std::string& method) {
    const std::string out = (dir / method).string();
    const Run r = run_rumex_command(
        {"plan", field.string(), "--radius", "0.5", "--headings", "8", "--refine", "0", "--method", method, "--out", out});
    INFO(r.err);
    REQUIRE(r.code == 0);
    return nlohmann::json::parse(std::ifstream(fs::path(out) / "plan.json"));
  };
  const auto exact = plan_with("exact"), coupled = plan_with("coupled");
  CHECK(exact["method"] == "exact");
  CHECK(exact["length_m"].get<double>() <= coupled["length_m"].get<double>() + 1e-9);
  rumex::dtsp::PlanOptions o;
  o.turning_radius_m = 0.5;
  o.headings = 8;
  const std::vector<rumex::dtsp::Weed> weeds{{0, 0}, {1, 2}, {3, 1}, {2, 3}, {0.5, 1.5}, {4, 4}};
  CHECK(exact["length_m"].get<double>() == Approx(rumex::dtsp::plan_exact(weeds, o).length_m).epsilon(1e-12));
  // Without refinement the plan is the optimum at the K headings: no bound of those tours exceeds it.
  CHECK(exact["turning_bound_m"].get<double>() <= exact["length_m"].get<double>() + 1e-9);
  CHECK(exact["search_length_m"].get<double>() == exact["length_m"].get<double>());

  // Beyond the exact planner's table: its message, and nothing written.
  std::string many = "x,y\n";
  for (int i = 0; i < 21; ++i) many += std::to_string(i) + "," + std::to_string(i % 3) + "\n";
  const auto big = write(dir, "big.csv", many);
  const std::string out = (dir / "big").string();
  const Run r = run_rumex_command({"plan", big.string(), "--method", "exact", "--out", out});
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Catch::Contains("exact plan: 21 weeds"));
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("rumex plan --population searches with a population of tours, as plan_coupled does with one",
          "[cli][plan][population]") {
  const fs::path dir = fresh_folder();
  const std::vector<rumex::dtsp::Weed> weeds = rumex::dtsp::clustered_field(40, 5.0, 5.0, 3);
  std::string csv = "x,y\n";
  for (const auto& w : weeds) csv += fmt::format("{:.17g},{:.17g}\n", w.x_m, w.y_m);
  const auto field = write(dir, "field.csv", csv);
  rumex::dtsp::PlanOptions o;
  o.turning_radius_m = 0.5;
  o.rounds = 2;  // a short single-tour search, so that the population's plan differs from it
  o.time_limit_s = 1e6;
  const double one_tour = rumex::dtsp::plan_coupled(weeds, o).length_m;
  o.population = 4;
  o.generations = 10;
  const double population = rumex::dtsp::plan_coupled(weeds, o).length_m;
  REQUIRE(population < one_tour - 1e-6);  // the premise: the option is visible in the plan

  const std::string out = (dir / "out").string();
  const Run r = run_rumex_command({"plan", field.string(), "--radius", "0.5", "--rounds", "2", "--population", "4",
                                   "--generations", "10", "--refine", "0", "--time-limit", "3600", "--out", out});  // ended by its counts
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto plan = nlohmann::json::parse(std::ifstream(fs::path(out) / "plan.json"));
  CHECK(plan["search_length_m"].get<double>() == Approx(population).epsilon(1e-12));
  fs::remove_all(dir);
}

TEST_CASE("rumex plan refuses bad input with one clear line and writes nothing", "[cli][plan][errors]") {
  const fs::path dir = fresh_folder();
  const std::string out = (dir / "out").string();
  struct Case {
    std::string name, csv;
    std::vector<std::string> extra;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"no header", "0,0\n1,1\n", {}, "field.csv:1: the first line must be a header"},
      {"not a number", "x,y\n0,0\n1,abc\n", {}, "field.csv:3: y = 'abc' is not a number"},
      {"nan", "x,y\n0,0\nnan,1\n", {}, "field.csv:3: x is not finite"},
      {"wrong field count", "x,y\n0,0\n1\n", {}, "field.csv:3: expected 2 fields, found 1"},
      {"duplicate", "x,y\n0,0\n1,1\n0,0\n", {}, "field.csv:4: duplicate weed, the same position as line 2"},
      {"empty field", "x,y\n", {}, "at least 2 weeds, found 0"},
      {"zero radius", "x,y\n0,0\n1,1\n", {"--radius", "0"}, "--radius"},
      {"no headings", "x,y\n0,0\n1,1\n", {"--headings", "0"}, "--headings"},
      {"unknown option", "x,y\n0,0\n1,1\n", {"--frobnicate"}, "frobnicate"},
      {"unknown method", "x,y\n0,0\n1,1\n", {"--method", "magic"}, "--method"},
  };
  for (const auto& c : cases) {
    SECTION(c.name) {
      const auto field = write(dir, "field.csv", c.csv);
      std::vector<std::string> args{"plan", field.string(), "--out", out};
      args.insert(args.end(), c.extra.begin(), c.extra.end());
      const Run r = run_rumex_command(args);
      INFO("stderr: " << r.err);
      CHECK(r.code != 0);
      CHECK_THAT(r.err, Catch::Contains(c.message));
      CHECK_FALSE(fs::exists(out));
    }
  }
  fs::remove_all(dir);
}
