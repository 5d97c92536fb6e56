// A standalone module of p(s) alone, so that tests (and users) can check the
// generated artificial reference against the runtime's Dubins geometry.
#pragma once

#include <vector>

#include "rumex/gen/c_emitter.hpp"

namespace rumex::models {

// dubins_segment_pose(s[1], segment[9], pose[3], w): pose = p(s), plus
// dubins_segment_tangent(...): d p / d s.
std::vector<rumex::gen::EmittedFile> dubins_segment_module();

}  // namespace rumex::models
