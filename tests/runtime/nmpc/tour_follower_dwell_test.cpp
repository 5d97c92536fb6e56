// The tour follower on a weed it stands on but is not yet sure of: the
// estimate's uncertainty decides when the weed counts as treated.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "../../support/unicycle_motion.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

// Drives one straight metre to a weed and stands there, the estimate's
// standard deviation given by `std_at(seconds since the dwell began)`.
// Returns the follower's visit of the weed, or when it retried it.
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
    const bool dwelling = follower.visits().empty() && std::isfinite(run.dwell_began_s);
    const double std_m = dwelling ? std_at(t - run.dwell_began_s) : 0.0;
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

}  // namespace

TEST_CASE("on the weed but not yet sure of it at the dwell's end, the robot stands on until it is, without a retry",
          "[nmpc][follower][dwell]") {
  // 3 cm of standard deviation: 1 mm + 3 x 3 cm is beyond the 5 cm
  // tolerance. Two seconds into the dwell the fixes have narrowed it to 2 mm.
  const DwellRun run = stand_on_weed([](double s) { return s < 2.0 ? 0.03 : 0.002; }, 60.0);
  REQUIRE(std::isfinite(run.dwell_began_s));
  CHECK_FALSE(run.retried);
  CHECK_FALSE(run.visit.missed);
  CHECK(run.visit.tries == 1);
  CHECK(run.visit.final_error_m < 0.005);
  CHECK(run.visit.treated_at_s >= run.dwell_began_s + 2.0 - 1e-9);  // not before it was sure
}

TEST_CASE("never sure enough, the robot stands a bounded time more, then retries the weed",
          "[nmpc][follower][dwell]") {
  const nmpc::FollowerSettings defaults;
  const DwellRun run = stand_on_weed([](double) { return 0.03; }, 60.0);
  REQUIRE(std::isfinite(run.dwell_began_s));
  REQUIRE(run.retried);
  const double stood_s = run.retried_at_s - run.dwell_began_s;
  CHECK(stood_s >= defaults.dwell_s + defaults.confirm_dwell_s - 1e-9);
  CHECK(stood_s <= defaults.dwell_s + defaults.confirm_dwell_s + 0.1 + 1e-9);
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
