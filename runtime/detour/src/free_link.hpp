// The one way detours connect two poses: the shortest Dubins word whose path is free.
#pragma once

#include <limits>
#include <optional>

#include "rumex/dubins/dubins.hpp"
#include "rumex/freespace/free_space.hpp"

namespace rumex::detour {

// The shortest of the six Dubins words from `from` to `to` whose path is free
// and shorter than `below_m`, or nothing. Words are tried shortest first, so
// a free shortest path costs one check.
std::optional<dubins::Path> shortest_free_link(const freespace::FreeSpace& space, const dubins::Pose& from,
                                               const dubins::Pose& to, double rho_m,
                                               double below_m = std::numeric_limits<double>::infinity());

// A path of one piece from `from` (the other two of length 0).
dubins::Path one_piece_path(const dubins::Pose& from, const dubins::Piece& piece, double rho_m);

// True iff the robot disc standing at `pose` is in contact with nothing.
bool pose_is_free(const freespace::FreeSpace& space, const dubins::Pose& pose, double rho_m);

}  // namespace rumex::detour
