// Free links between poses: the six Dubins words sorted by length, the first free one kept.
#include "free_link.hpp"

#include <algorithm>
#include <array>

namespace rumex::detour {

std::optional<dubins::Path> shortest_free_link(const freespace::FreeSpace& space, const dubins::Pose& from,
                                               const dubins::Pose& to, double rho_m, double below_m) {
  std::array<dubins::Path, 6> words;
  std::size_t n = 0;
  for (const auto& path : dubins::every_word(from, to, rho_m))
    if (path && path->length_m() < below_m) words[n++] = *path;
  // Stable, so that equal lengths keep the words' fixed order: the same inputs pick the same word.
  std::stable_sort(words.begin(), words.begin() + n,
                   [](const dubins::Path& a, const dubins::Path& b) { return a.length_m() < b.length_m(); });
  for (std::size_t i = 0; i < n; ++i)
    if (space.is_free(words[i])) return words[i];
  return std::nullopt;
}

dubins::Path one_piece_path(const dubins::Pose& from, const dubins::Piece& piece, double rho_m) {
  // Laid out as the Dubins word it is a case of, so that a consumer reading
  // words and curvatures together (the NMPC's segment parameters) sees no
  // contradiction: an arc is the first piece of LSL or RSR, a straight line
  // the middle piece of LSL.
  dubins::Path path;
  path.start = from;
  path.turning_radius_m = rho_m;
  const bool right = piece.curvature_per_m < 0.0;
  const double k = (right ? -1.0 : 1.0) / rho_m;
  path.word = right ? dubins::Word::kRSR : dubins::Word::kLSL;
  if (piece.curvature_per_m == 0.0)
    path.pieces = {dubins::Piece{k, 0.0}, dubins::Piece{0.0, piece.length_m}, dubins::Piece{k, 0.0}};
  else
    path.pieces = {dubins::Piece{k, piece.length_m}, dubins::Piece{0.0, 0.0}, dubins::Piece{k, 0.0}};
  return path;
}

bool pose_is_free(const freespace::FreeSpace& space, const dubins::Pose& pose, double rho_m) {
  return space.is_free(one_piece_path(pose, dubins::Piece{0.0, 0.0}, rho_m));
}

}  // namespace rumex::detour
