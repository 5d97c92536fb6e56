// The robot's start pose (--start) against the field it is to weed.
#pragma once

#include <vector>

#include "rumex/io/field_file.hpp"

namespace rumex::cli {

// A start farther than this from the weeds' bounding box is a transfer drive,
// not the start of weeding (and its lead-in would be driven at weeding pace,
// 0.5 m/s, by the NMPC): drive there first.
inline constexpr double kMaxStartDistance_m = 200.0;

// Throws io::InputError naming --start if `start` (x, y, heading; empty:
// none) lies more than kMaxStartDistance_m from the weeds' bounding box or
// outside the field's fence: the robot would drive outside it. Finiteness and
// range of each number are --start's validators' job.
void check_start_pose(const std::vector<double>& start, const io::LoadedField& loaded);

}  // namespace rumex::cli
