// One Dubins segment as the 9 parameters of models/ocp's artificial reference:
// start x, y, heading, then (curvature, length) of pieces 1, 2 and 3.
#pragma once

#include <array>

#include "rumex/dubins/dubins.hpp"

namespace rumex::nmpc {

// What a module's constant segment_size must say (checked at load).
inline constexpr int kSegmentSize = 9;

inline std::array<double, kSegmentSize> segment_parameters(const dubins::Path& path) {
  return {path.start.x_m,
          path.start.y_m,
          path.start.heading_rad,
          path.pieces[0].curvature_per_m,
          path.pieces[0].length_m,
          path.pieces[1].curvature_per_m,
          path.pieces[1].length_m,
          path.pieces[2].curvature_per_m,
          path.pieces[2].length_m};
}

}  // namespace rumex::nmpc
