// The generated artificial reference p(s) is the runtime's Dubins segment, to
// rounding, for every word: the two were written independently (symbolic chord
// form with select in models/, numeric geometry in runtime/dubins).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dubins_segment.h"
#include "rumex/dubins/dubins.hpp"
#include "rumex/nmpc/segment_parameters.hpp"

using namespace rumex::dubins;


TEST_CASE("generated p(s) matches the Dubins segment to 1e-12 for all six words", "[nmpc][reference]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> position(-2.0, 2.0), angle(-3.14, 3.14);
  std::vector<double> work(DUBINS_SEGMENT_WORK_SIZE);
  for (Word word : kAllWords) {
    int checked = 0;
    while (checked < 30) {
      const Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
      const auto path = path_of_word(a, b, 0.5, word);
      if (!path) continue;
      ++checked;
      const auto segment = rumex::nmpc::segment_parameters(*path);
      const double length = path->length_m();
      for (int i = 0; i <= 200; ++i) {
        const double s = i / 200.0;
        double pose[3], tangent[3];
        dubins_segment_pose(&s, segment.data(), pose, work.data());
        dubins_segment_tangent(&s, segment.data(), tangent, work.data());
        const Pose expected = path->pose_at(s * length);
        INFO(to_string(word) << " at s = " << s);
        CHECK(std::fabs(pose[0] - expected.x_m) <= 1e-12 * std::max(1.0, length));
        CHECK(std::fabs(pose[1] - expected.y_m) <= 1e-12 * std::max(1.0, length));
        CHECK(std::fabs(pose[2] - expected.heading_rad) <= 1e-12 * std::max(1.0, length));
        // d p / d s = L (cos heading, sin heading, curvature): the exact tangent.
        CHECK(std::fabs(tangent[0] - length * std::cos(pose[2])) <= 1e-12 * std::max(1.0, length));
        CHECK(std::fabs(tangent[1] - length * std::sin(pose[2])) <= 1e-12 * std::max(1.0, length));
      }
    }
  }
}
