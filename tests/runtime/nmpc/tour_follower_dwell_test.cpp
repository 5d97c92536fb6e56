// The tour follower on a weed it stands on but is not yet sure of: the
// estimate's uncertainty decides when the weed counts as treated.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../../support/unicycle_motion.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

// Drives one straight metre to a weed and stands there, the estimate's
// standard deviation given by `std_at(seconds since the dwell began)`
// (std_at(0) on the way). Returns the follower's visit of the weed, or when
// it retried it.
struct DwellRun {
  nmpc::WeedVisit visit;
  bool retried = false;
  double retried_at_s = NAN;
  double dwell_began_s = NAN;
};

template <class StdAt>
DwellRun stand_on_weed(StdAt std_at, double until_s, const nmpc::FollowerSettings& settings = {}) {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  const dubins::Path segment = dubins::shortest_path({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.55);
  nmpc::TourFollower follower(controller, {segment}, settings);
  std::vector<double> state{0.0, 0.0, 0.0};
  DwellRun run;
  constexpr double kDt = 0.1;
  for (double t = 0.0; t < until_s && !follower.done(); t += kDt) {
    const double since_dwell_s = std::isfinite(run.dwell_began_s) ? t - run.dwell_began_s : 0.0;
    const double std_m = follower.visits().empty() ? std_at(since_dwell_s) : 0.0;
    const auto out = follower.update(state, t, true, std_m);
    if (out.phase == nmpc::Phase::kDwelling && !std::isfinite(run.dwell_began_s)) run.dwell_began_s = t;
    if (out.event == nmpc::Event::kRetry) {
      run.retried = true;
      run.retried_at_s = t;
      return run;
    }
    test::move_unicycle(state, out.step.input, kDt);
  }
  if (!follower.visits().empty()) run.visit = follower.visits().front();
  return run;
}

// A standing robot's fixes add information at a steady rate: 1/sigma^2
// grows by `per_s` a second from 3 cm at the dwell's start.
auto narrowing(double per_s) {
  return [per_s](double s) { return 1.0 / std::sqrt(1.0 / (0.03 * 0.03) + per_s * std::max(0.0, s)); };
}

}  // namespace

TEST_CASE("on the weed but not yet sure of it at the dwell's end, the robot stands on until it is, without a retry",
          "[nmpc][follower][dwell]") {
  // 1 mm + 3 sigmas is within the 5 cm once sigma <= 1.63 cm: at 1000 / m^2
  // a second, 2.64 s into the dwell, 1.64 s past its end.
  const DwellRun run = stand_on_weed(narrowing(1000.0), 60.0);
  REQUIRE(std::isfinite(run.dwell_began_s));
  CHECK_FALSE(run.retried);
  CHECK_FALSE(run.visit.missed);
  CHECK(run.visit.tries == 1);
  CHECK(run.visit.final_error_m < 0.005);
  CHECK(run.visit.treated_at_s >= run.dwell_began_s + 2.64 - 0.1);  // not before it was sure
  CHECK(run.visit.treated_at_s <= run.dwell_began_s + 2.64 + 0.1 + 1e-9);
}

TEST_CASE("an estimate that narrows too slowly to be sure by the wait's end is retried at the dwell's end, not after it",
          "[nmpc][follower][dwell]") {
  const nmpc::FollowerSettings defaults;
  // At 20 / m^2 a second sigma is still 2.83 cm at the wait's end (7 s):
  // 1 mm + 3 x 2.83 cm is beyond the tolerance even had the estimate moved
  // toward the weed by twice what those fixes can move it (0.92 cm).
  SECTION("the default: retried as the dwell ends") {
    const DwellRun run = stand_on_weed(narrowing(20.0), 60.0);
    REQUIRE(run.retried);
    CHECK(run.retried_at_s - run.dwell_began_s == Approx(defaults.dwell_s).margin(0.1 + 1e-9));
  }
  SECTION("one that does not narrow at all: the same") {
    const DwellRun run = stand_on_weed([](double) { return 0.03; }, 60.0);
    REQUIRE(run.retried);
    CHECK(run.retried_at_s - run.dwell_began_s == Approx(defaults.dwell_s).margin(0.1 + 1e-9));
  }
  SECTION("with every hope (confirm_hope_sigmas infinite) the robot stands the whole bounded wait, then retries") {
    nmpc::FollowerSettings hopeful;
    hopeful.confirm_hope_sigmas = INFINITY;
    const DwellRun run = stand_on_weed(narrowing(20.0), 60.0, hopeful);
    REQUIRE(run.retried);
    const double stood_s = run.retried_at_s - run.dwell_began_s;
    CHECK(stood_s >= defaults.dwell_s + defaults.confirm_dwell_s - 1e-9);
    CHECK(stood_s <= defaults.dwell_s + defaults.confirm_dwell_s + 0.1 + 1e-9);
  }
}

TEST_CASE("treated needs the estimate within the tolerance by three of its standard deviations", "[nmpc][follower][dwell]") {
  // 2 cm of standard deviation on a robot a millimetre from the weed:
  // 1 mm + 2 x 2 cm is within the 5 cm, 1 mm + 3 x 2 cm is not.
  const auto two_cm = [](double) { return 0.02; };
  SECTION("the default, three: not sure enough, the weed is retried") {
    const DwellRun run = stand_on_weed(two_cm, 60.0);
    CHECK(run.retried);
  }
  SECTION("two, as before: the weed counts as treated at the dwell's end") {
    nmpc::FollowerSettings two_sigmas;
    two_sigmas.treated_confidence_sigmas = 2.0;
    const DwellRun run = stand_on_weed(two_cm, 60.0, two_sigmas);
    CHECK_FALSE(run.retried);
    CHECK_FALSE(run.visit.missed);
    CHECK(run.visit.treated_at_s == Approx(run.dwell_began_s + two_sigmas.dwell_s).margin(0.1 + 1e-9));
  }
}

TEST_CASE("a negative or NaN confirm_hope_sigmas is refused", "[nmpc][follower][dwell][errors]") {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  const std::vector tour{dubins::shortest_path({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.55)};
  for (const double hope : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    nmpc::FollowerSettings s;
    s.confirm_hope_sigmas = hope;
    CHECK_THROWS_AS(nmpc::TourFollower(controller, tour, s), std::invalid_argument);
  }
}
