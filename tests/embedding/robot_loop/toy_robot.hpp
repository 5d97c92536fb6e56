// The "robot" of the embedding examples: a unicycle integrated in fine Euler
// steps. On a real robot read_pose() is the localisation and apply() the
// motors.
#pragma once

#include <cmath>
#include <vector>

struct ToyRobot {
  double x = 0.0, y = 0.0, heading = 0.0;
  std::vector<double> read_pose() const { return {x, y, heading}; }
  void apply(double v, double omega, double dt) {  // one sample
    for (int i = 0; i < 100; ++i) {
      x += v * std::cos(heading) * dt / 100;
      y += v * std::sin(heading) * dt / 100;
      heading += omega * dt / 100;
    }
  }
};
