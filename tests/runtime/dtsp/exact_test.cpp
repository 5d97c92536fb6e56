// The exact planner (subset dynamic programming) against enumeration, and the
// coupled search against the exact planner on fields too big to enumerate:
// patches of weeds, where a search has most to find.
#include <catch2/catch.hpp>

#include "../../support/brute_force_gtsp.hpp"
#include "../../support/sanitized.hpp"
#include "rumex/dtsp/planner.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"

using namespace rumex::dtsp;
using rumex::test::brute_force_dubins;


TEST_CASE("the exact plan is the optimum that enumeration finds, closed and open", "[dtsp][exact]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto w = uniform_field(5 + static_cast<int>(seed % 2), 3.0, 3.0, seed);  // 5 or 6 weeds
    PlanOptions o;
    o.headings = 4;
    const Plan closed = plan_exact(w, o);
    CHECK(closed.closed);
    CHECK(closed.order.front() == 0);
    CHECK(closed.length_m == Approx(dubins_tour_length(w, closed.order, closed.headings_rad, 0.5)).epsilon(1e-12));
    CHECK(closed.length_m == Approx(brute_force_dubins(w, 4, 0.5)).epsilon(1e-12));

    // Open: five weeds.
    const std::vector<Weed> five(w.begin(), w.begin() + 5);
    OpenEnds ends{{-1.0, -1.0, 0.4 * static_cast<double>(seed)}, std::nullopt};
    if (seed % 2 == 0) ends.end = rumex::dubins::Pose{4.0, 4.0, 1.0};
    o.open = ends;
    const Plan open = plan_exact(five, o);
    CHECK_FALSE(open.closed);
    CHECK(open.order.size() == five.size());
    CHECK(open.length_m == Approx(dubins_path_length(five, open.order, open.headings_rad, 0.5, ends)).epsilon(1e-12));
    CHECK(open.length_m == Approx(brute_force_dubins(five, 4, 0.5, ends)).epsilon(1e-12));
  }
}

namespace {

// Measured: the optimum on 29 of these 30 instances (K = 4, 10, 16), the
// other 0.04 % above it (K = 4, seed 6). Each K allows one miss, and no plan
// more than 0.1 % above the optimum. One test case per K, so that ctest runs
// them side by side: under the sanitizers the K = 16 tables are minutes
// (there three seeds: 100 s of the ASan step's 600 for ten).
void check_coupled_reaches_optimum(int k, int population = 0) {
  const int seeds = rumex::test::cases(10, 3);
  int found = 0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
    const auto w = clustered_field_at_paper_density(12, seed);  // two patches
    PlanOptions o;
    o.headings = k;
    o.time_limit_s = 60;
    const double optimum = plan_exact(w, o).length_m;
    // 200 kicks in a row without improvement (the default's 1000 cost the
    // sanitizer builds minutes here; 200 in all already reached these optima).
    o.rounds = 200;
    o.population = population;
    o.generations = 50;
    const double coupled = plan_coupled(w, o).length_m;
    INFO("K " << k << ", population " << population << ", seed " << seed << ": coupled " << coupled << ", optimum "
              << optimum);
    CHECK(coupled >= optimum - 1e-9);  // the exact plan is never beaten
    CHECK(coupled <= optimum * 1.001);
    found += coupled <= optimum + 1e-9;
  }
  INFO("K " << k);
  CHECK(found >= seeds - 1);
}

}  // namespace

TEST_CASE("the coupled search reaches the exact optimum on clustered fields of 12 weeds, K = 4", "[dtsp][exact][optimum][long]") {
  check_coupled_reaches_optimum(4);
}

TEST_CASE("the coupled search reaches the exact optimum on clustered fields of 12 weeds, K = 10", "[dtsp][exact][optimum][long]") {
  check_coupled_reaches_optimum(10);
}

TEST_CASE("the coupled search reaches the exact optimum on clustered fields of 12 weeds, K = 16", "[dtsp][exact][optimum][long]") {
  check_coupled_reaches_optimum(16);
}

TEST_CASE("a population search reaches the exact optimum on clustered fields of 12 weeds, K = 10",
          "[dtsp][exact][optimum][population][long]") {
  check_coupled_reaches_optimum(10, 8);
}

TEST_CASE("the exact planner refuses fields beyond its table and bad input", "[dtsp][exact][errors]") {
  PlanOptions o;
  o.headings = 10;
  CHECK_THROWS_WITH(plan_exact(uniform_field(21, 10.0, 10.0, 1), o), Catch::Contains("at most 20 weeds"));
  // 20 weeds at K = 10: 2^19 19 10 = 100 M entries, over the 67 M cap.
  CHECK_THROWS_WITH(plan_exact(uniform_field(20, 10.0, 10.0, 1), o), Catch::Contains("table entries"));
  CHECK_THROWS_WITH(plan_exact({{0, 0}, {0, 0}}, o), Catch::Contains("weeds 0 and 1"));
  o.headings = 0;
  CHECK_THROWS_WITH(plan_exact({{0, 0}, {1, 1}}, o), Catch::Contains("at least 1"));
}
