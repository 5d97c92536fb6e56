// A robot program on rumex, from the weed map to the last weed: plan the
// order and the headings (rumex::dtsp), join the stops by Dubins segments,
// and drive them at 10 Hz with the tour follower, which stops on each weed,
// dwells, retries a missed approach and never waits for ever. Here the
// "robot" is toy_robot.hpp's unicycle; on a real robot, read_pose() and
// apply() talk to the localisation and the motors.
//
// Exit code 0 when every weed was stood on within 5 cm.
#include <cmath>
#include <cstdio>
#include <vector>

#include "rumex/dtsp/planner.hpp"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "rumex/nmpc/tour_follower.hpp"
#include "toy_robot.hpp"
#include "unicycle_nlp.h"  // the generated solver of the paper's model

int main() {
  using namespace rumex;
  // The weed map (metres, in the field's own frame).
  const std::vector<dtsp::Weed> weeds{{0.0, 0.0}, {3.0, 1.0}, {5.0, -1.0}, {2.5, -3.0}, {-0.5, -2.0}};

  // 1. The coupled Dubins TSP: the order and a heading per weed at once.
  dtsp::PlanOptions options;
  options.turning_radius_m = 0.55;  // above the controller's r_min (0.5 m), for slack
  options.time_limit_s = 1.0;
  const dtsp::Plan plan = dtsp::plan_coupled(weeds, options);
  std::printf("tour of %zu weeds, %.2f m\n", weeds.size(), plan.length_m);

  // 2. Segments: from each stop to the next, and back to the first (the
  //    robot starts standing on it and treats it last).
  std::vector<dubins::Pose> stops;
  for (std::size_t i = 0; i < plan.order.size(); ++i)
    stops.push_back({weeds[plan.order[i]].x_m, weeds[plan.order[i]].y_m, plan.headings_rad[i]});
  std::vector<dubins::Path> tour;
  for (std::size_t i = 0; i < stops.size(); ++i)
    tour.push_back(dubins::shortest_path(stops[i], stops[(i + 1) % stops.size()], options.turning_radius_m));

  // 3. The controller (built once: Ipopt and every buffer) and the follower.
  nmpc::NmpcController controller(unicycle_nlp);
  nmpc::FollowerSettings follow;
  follow.turning_radius_m = options.turning_radius_m;  // of its own retry paths
  nmpc::TourFollower follower(controller, tour, follow);

  // 4. The loop: pose in, (v, omega) out, every 0.1 s.
  ToyRobot robot{stops[0].x_m, stops[0].y_m, stops[0].heading_rad};
  const double dt = controller.layout().dt_s;
  for (int k = 0; k < 20000 && !follower.done(); ++k) {
    const nmpc::TourFollower::Output out = follower.update(robot.read_pose(), k * dt);
    robot.apply(out.step.input[0], out.step.input[1], dt);
  }

  int treated = 0;
  for (const nmpc::WeedVisit& v : follower.visits()) {
    std::printf("segment %d: %s at %.1f s, error %.4f m, %d tries\n", v.segment, v.missed ? "missed" : "treated",
                v.treated_at_s, v.final_error_m, v.tries);
    treated += !v.missed && v.final_error_m <= 0.05;
  }
  std::printf("%d of %zu weeds treated, %d failed solves\n", treated, weeds.size(), controller.failed_solves());
  return follower.done() && treated == static_cast<int>(weeds.size()) ? 0 : 1;
}
