// The cost's distance pull and progress reward (issue 17,
// models/ocp/distance_pull.hpp): the module's default drives at the limits
// and brakes late; the paper's cost, still an option, crawls onto every weed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../../support/applied_inputs.hpp"
#include "../../support/fixed_tour.hpp"
#include "../../support/untimed_settings.hpp"
#include "rumex/nmpc/segment_parameters.hpp"
#include "rumex/sim/closed_loop.hpp"
#include "unicycle_nlp.h"

using namespace rumex;

namespace {

sim::SimulationResult drive(const std::vector<dubins::Path>& tour, const nmpc::Tuning& tuning) {
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  controller.set_tuning(tuning);
  const dubins::Pose& start = tour.front().start;
  return sim::simulate(controller, tour, {start.x_m, start.y_m, start.heading_rad});
}

double finished_at_s(const sim::SimulationResult& r) { return r.visits.empty() ? 0.0 : r.visits.back().treated_at_s; }

void check_every_weed_every_solve(const sim::SimulationResult& r, std::size_t weeds) {
  REQUIRE(r.finished);
  REQUIRE(r.visits.size() == weeds);
  for (const auto& v : r.visits) {
    INFO("weed " << v.segment);
    CHECK_FALSE(v.missed);
    CHECK(v.final_error_m <= 0.05);
  }
  CHECK(r.solver_failures == 0);
  CHECK(r.trouble.retries == 0);
  CHECK(r.trouble.rejoins == 0);
  test::check_applied_inputs(r);
}

double objective(const std::vector<double>& x, const std::vector<double>& p) {
  std::vector<double> work(unicycle_nlp.work_size);
  double f = 0.0;
  unicycle_nlp.f(x.data(), p.data(), &f, work.data());
  return f;
}

}  // namespace

TEST_CASE("the distance pull and the progress reward are the only difference from the paper's cost", "[sim][cost]") {
  // A straight 2 m segment, the robot at its start, the predicted states
  // scattered about it and s halfway: the default objective less the paper's
  // is w_d sum_k (sqrt(|pos(k) - p(s)|^2 + d^2) - d) over k = 0..N-1 plus
  // w_p (1 - s) L, and with both weights 0 the smoothing radius changes
  // nothing.
  const auto segment = dubins::shortest_path({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, test::kTourRadius);
  std::vector<double> p(unicycle_nlp.p_default, unicycle_nlp.p_default + unicycle_nlp.np);
  const auto seg = nmpc::segment_parameters(segment);
  std::copy(seg.begin(), seg.end(), p.begin() + UNICYCLE_NLP_P_SEGMENT);
  std::vector<double> x(unicycle_nlp.n, 0.0);
  const int N = UNICYCLE_NLP_HORIZON, stage = UNICYCLE_NLP_STAGE_SIZE;
  for (int k = 1; k <= N; ++k) {
    x[UNICYCLE_NLP_X_X1 + (k - 1) * stage] = 0.1 * k;
    x[UNICYCLE_NLP_X_X1 + (k - 1) * stage + 1] = 0.03 * std::sin(k);
    x[UNICYCLE_NLP_X_U0 + (k - 1) * stage] = 0.2;
  }
  const double s = 0.5, target_x = s * segment.length_m();
  x[UNICYCLE_NLP_X_S] = s;

  const double d = unicycle_nlp.p_default[UNICYCLE_NLP_P_DISTANCE_SMOOTHING];
  double pull = 0.0;
  for (int k = 0; k < N; ++k) {
    const double px = k == 0 ? 0.0 : x[UNICYCLE_NLP_X_X1 + (k - 1) * stage];
    const double py = k == 0 ? 0.0 : x[UNICYCLE_NLP_X_X1 + (k - 1) * stage + 1];
    pull += std::sqrt((px - target_x) * (px - target_x) + py * py + d * d) - d;
  }
  const double w_d = unicycle_nlp.p_default[UNICYCLE_NLP_P_DISTANCE_WEIGHT];
  const double w_p = unicycle_nlp.p_default[UNICYCLE_NLP_P_PROGRESS_WEIGHT];
  REQUIRE(w_d > 0.0);  // the module's default is the new cost
  REQUIRE(w_p > 0.0);
  const double with = objective(x, p);
  // Tuning::paper_cost() sets both weights to 0.
  const nmpc::Tuning paper = nmpc::Tuning::paper_cost();
  p[UNICYCLE_NLP_P_DISTANCE_WEIGHT] = *paper.distance_weight;
  p[UNICYCLE_NLP_P_PROGRESS_WEIGHT] = *paper.progress_weight;
  const double without = objective(x, p);
  CHECK(with - without == Approx(w_d * pull + w_p * (1 - s) * segment.length_m()).epsilon(1e-9));
  p[UNICYCLE_NLP_P_DISTANCE_SMOOTHING] = 0.5;
  CHECK(objective(x, p) == without);
}

TEST_CASE("the default cost drives the ten-weed tour in less simulated time than the paper's, as well",
          "[sim][closed-loop][cost]") {
  const auto tour = test::fixed_tour();
  const auto fast = drive(tour, {});
  const auto paper = drive(tour, nmpc::Tuning::paper_cost());
  check_every_weed_every_solve(fast, tour.size());
  check_every_weed_every_solve(paper, tour.size());
  INFO("default " << finished_at_s(fast) << " s, paper " << finished_at_s(paper) << " s");
  CHECK(finished_at_s(fast) < 0.75 * finished_at_s(paper));  // measured: 64.0 s against 100.4 s
}

TEST_CASE("a straight approach with the default cost: full speed, braked late, at rest when it arrives",
          "[sim][closed-loop][cost]") {
  // 3 m straight from rest: the floor is 1 s accelerating at the rate limit
  // (0.05 m/s per 0.1 s sample), 5 s at 0.5 m/s and 1 s braking, as
  // mission::rest_to_rest_s has it. The paper's cost takes far longer: its
  // pull fades near the weed and the robot crawls.
  const std::vector<dubins::Path> tour{
      dubins::shortest_path({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, test::kTourRadius)};
  const double floor_s = 7.0;
  auto arrival_s = [](const sim::SimulationResult& r) -> double {  // first sample within 1 cm of the weed
    for (const auto& row : r.log)
      if (std::hypot(row.state[0] - 3.0, row.state[1]) <= 0.01) return row.t_s;
    return std::numeric_limits<double>::infinity();
  };

  const auto fast = drive(tour, {});
  check_every_weed_every_solve(fast, 1);
  double top_speed = 0.0;
  for (const auto& row : fast.log) top_speed = std::max(top_speed, row.input[0]);
  CHECK(top_speed >= 0.5 - 1e-6);
  const double arrived = arrival_s(fast);
  CHECK(arrived <= floor_s + 0.3);  // measured: 6.8 s
  // Braked late: from the last sample near full speed to the weed in about
  // the 1 s that braking at the rate limit takes, never faster than that
  // braking allows (plus one sample's change), and at rest on arrival.
  double last_fast_s = 0.0, at_rest_s = 0.0;
  for (const auto& row : fast.log) {
    const double to_go_m = std::hypot(row.state[0] - 3.0, row.state[1]);
    CHECK(row.input[0] <= std::sqrt(2 * 0.5 * to_go_m) + 0.05 + 1e-9);
    if (row.input[0] >= 0.45) last_fast_s = row.t_s;
    if (at_rest_s == 0.0 && row.t_s > arrived && row.input[0] < 0.01) at_rest_s = row.t_s;
  }
  CHECK(arrived - last_fast_s <= 1.2);  // measured: 0.9 s
  CHECK(at_rest_s - arrived <= 0.3);  // measured: 0.1 s

  const auto paper = drive(tour, nmpc::Tuning::paper_cost());
  check_every_weed_every_solve(paper, 1);
  CHECK(arrival_s(paper) > arrived + 1.0);
}

TEST_CASE("a via point on a straight line is passed at speed with the default cost", "[sim][closed-loop][cost]") {
  // Two straight 2 m segments joined at a via point (no weed at x = 2 m):
  // the follower moves on 0.3 m before it, so the prediction's braking onto
  // the joint never reaches the robot.
  const std::vector<dubins::Path> tour{
      dubins::shortest_path({0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, test::kTourRadius),
      dubins::shortest_path({2.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, test::kTourRadius)};
  nmpc::NmpcController controller(unicycle_nlp, test::untimed());
  sim::SimulationSettings settings;
  settings.ends_on_weed = {false, true};
  const auto r = sim::simulate(controller, tour, {0.0, 0.0, 0.0}, settings);
  check_every_weed_every_solve(r, 1);
  double slowest_near_joint = std::numeric_limits<double>::infinity();
  for (const auto& row : r.log)
    if (std::fabs(row.state[0] - 2.0) <= 0.3) slowest_near_joint = std::min(slowest_near_joint, row.input[0]);
  CHECK(slowest_near_joint >= 0.45);
}

TEST_CASE("on a long straight the progress reward keeps the pull from holding s short of the weed",
          "[sim][closed-loop][cost]") {
  // 25 m: the paper's offset cost pushes s on by 2 q_s (1 - s) / L per
  // metre, too little against the pull's 60 near s = 1 (measured without the
  // reward: 2.6 cm short at rest, then a crawl of 11 s).
  const std::vector<dubins::Path> tour{
      dubins::shortest_path({0.0, 0.0, 0.0}, {25.0, 0.0, 0.0}, test::kTourRadius)};
  const auto with = drive(tour, {});
  check_every_weed_every_solve(with, 1);
  CHECK(with.visits.front().final_error_m <= 0.002);
  CHECK(finished_at_s(with) <= 25.0 / 0.5 + 1.0 + 1.0 + 1.0);  // the floor, the dwell and 1 s

  nmpc::Tuning pull_alone;
  pull_alone.progress_weight = 0.0;
  const auto without = drive(tour, pull_alone);
  REQUIRE(without.visits.size() == 1);
  CHECK(without.visits.front().final_error_m > 0.01);
}
