// The smallest robot loop on rumex: at 10 Hz, read the pose, ask the NMPC for
// (v, omega), apply it. Here the "robot" is a unicycle integrated in this
// file; on a real robot, read_pose() and apply() talk to the hardware.
//
// Exit code 0 when the robot stands on the weed within 5 cm.
#include <cmath>
#include <cstdio>
#include <vector>

#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/nmpc_controller.hpp"
#include "unicycle_nlp.h"  // the generated solver of the paper's model

namespace {

struct Robot {
  double x = 0.0, y = 0.0, heading = 0.0;
  std::vector<double> read_pose() const { return {x, y, heading}; }
  void apply(double v, double omega, double dt) {  // one sample, fine Euler steps
    for (int i = 0; i < 100; ++i) {
      x += v * std::cos(heading) * dt / 100;
      y += v * std::sin(heading) * dt / 100;
      heading += omega * dt / 100;
    }
  }
};

}  // namespace

int main() {
  using namespace rumex;
  const dubins::Pose start{0.0, 0.0, 0.0}, weed{2.0, 1.0, 1.5708};
  nmpc::NmpcController controller(unicycle_nlp);  // built once: Ipopt and buffers
  controller.set_segment(dubins::shortest_path(start, weed, 0.55), start.heading_rad);

  Robot robot;
  const double dt = controller.layout().dt_s;  // 0.1 s: 10 Hz
  for (int k = 0; k < 400; ++k) {
    const nmpc::StepResult out = controller.step(robot.read_pose());
    robot.apply(out.input[0], out.input[1], dt);
    const double error = std::hypot(robot.x - weed.x_m, robot.y - weed.y_m);
    if (k % 10 == 0) std::printf("t = %4.1f s  v = %.3f m/s  omega = %+.3f rad/s  s = %.3f  error = %.3f m\n", k * dt, out.input[0], out.input[1], out.s, error);
    if (error < 0.05 && std::fabs(out.input[0]) < 1e-3 && out.s > 0.999) {
      std::printf("on the weed after %.1f s, error %.4f m, %d failed solves\n", k * dt, error, controller.failed_solves());
      return 0;
    }
  }
  std::printf("did not reach the weed\n");
  return 1;
}
