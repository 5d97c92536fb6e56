// A robot program whose weed map is incomplete: plan what the drone mapped,
// then drive with rumex::mission::LiveMission, which takes the weeds the
// robot's camera finds on the way (add_weed) and drops the mapped ones that
// are not there (remove_weed) while the controller drives, switching legs
// only at a weed. Here the "robot" is toy_robot.hpp's unicycle and the
// "camera" a range check against the true weeds; on a real robot they are
// the localisation, the motors and the detector.
//
// Exit code 0 when every true weed was stood on within 5 cm and the false
// one never.
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "rumex/mission/live_mission.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "toy_robot.hpp"
#include "unicycle_nlp.h"  // the generated solver of the paper's model

namespace {

// A forward camera: 3 m, 120 degrees.
bool in_view(const ToyRobot& r, const rumex::dtsp::Weed& w) {
  const double dx = w.x_m - r.x, dy = w.y_m - r.y;
  const double bearing = std::remainder(std::atan2(dy, dx) - r.heading, 2.0 * M_PI);
  return dx * dx + dy * dy <= 9.0 && std::abs(bearing) <= M_PI / 3.0;
}

}  // namespace

int main() {
  using namespace rumex;
  // What the drone mapped (the last one is a false detection), and the
  // weeds it missed, which the robot will find.
  const std::vector<dtsp::Weed> mapped{{1.0, 0.0}, {4.0, 1.0}, {6.0, -1.0}, {3.0, -3.0}, {0.0, -2.5}, {5.0, -2.0}};
  const int false_one = 5;
  std::vector<dtsp::Weed> missed{{2.5, 0.8}, {5.5, 0.0}, {1.5, -2.8}};

  // 1. The plan of the map: an open path from where the robot stands.
  const dubins::Pose start{-1.0, 0.0, 0.0};
  dtsp::PlanOptions options;
  options.turning_radius_m = 0.55;  // above the controller's r_min (0.5 m)
  options.time_limit_s = 1.0;
  options.open = dtsp::OpenEnds{start, std::nullopt};
  const dtsp::Plan plan = dtsp::plan_coupled(mapped, options);

  // 2. The mission: the controller (built once), the live tour and its follower.
  nmpc::NmpcController controller(unicycle_nlp);
  mission::LiveMissionSettings settings;
  settings.tour.turning_radius_m = options.turning_radius_m;
  mission::LiveMission live(controller, mapped, plan, start, settings);

  // 3. The loop: camera, then pose in, (v, omega) out, every 0.1 s.
  ToyRobot robot{start.x_m, start.y_m, start.heading_rad};
  const double dt = controller.layout().dt_s;
  std::set<int> true_ids{0, 1, 2, 3, 4};
  for (int k = 0; k < 20000 && !live.done(); ++k) {
    const double t = k * dt;
    for (auto it = missed.begin(); it != missed.end();) {
      if (!in_view(robot, *it)) { ++it; continue; }
      true_ids.insert(live.add_weed(*it, t));
      it = missed.erase(it);
    }
    if (live.tour().contains(false_one) && in_view(robot, mapped[false_one])) live.remove_weed(false_one, t);
    const nmpc::DriverOutput out = live.update(robot.read_pose(), t);
    robot.apply(out.step.input[0], out.step.input[1], dt);
  }

  std::set<int> treated;
  for (std::size_t k = 0; k < live.visits().size(); ++k) {
    const nmpc::WeedVisit& v = live.visits()[k];
    const dubins::Pose weed = live.visited_weed(k);
    std::printf("weed %d at (%.2f, %.2f): %s at %.1f s, error %.4f m, %d tries\n", live.visit_ids()[k], weed.x_m,
                weed.y_m, v.missed ? "missed" : "treated", v.treated_at_s, v.final_error_m, v.tries);
    if (!v.missed && v.final_error_m <= 0.05) treated.insert(live.visit_ids()[k]);
  }
  for (const mission::LiveEvent& e : live.log())
    std::printf("%6.1f s  %-8s weed %d  %.3f ms  tour %.2f -> %.2f m\n", e.t_s, mission::to_string(e.kind), e.weed_id,
                e.latency_ms, e.length_before_m, e.length_after_m);
  std::printf("%zu of %zu true weeds treated (%zu found on the way), false one %s, %d failed solves\n", treated.size(),
              true_ids.size(), true_ids.size() - 5, treated.count(false_one) ? "visited" : "never visited",
              controller.failed_solves());
  return live.done() && missed.empty() && treated == true_ids ? 0 : 1;
}
