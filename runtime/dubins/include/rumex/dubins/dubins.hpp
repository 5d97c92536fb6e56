// Dubins paths: the shortest curve between two poses for a vehicle that drives
// forward and turns no tighter than a minimum radius. Each is at most three
// pieces of constant curvature (L = left arc, S = straight, R = right arc).
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace rumex::dubins {

// A planar pose: position in metres, heading in radians (counter-clockwise from +x).
struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

enum class Word { kLSL, kRSR, kLSR, kRSL, kRLR, kLRL };
inline constexpr std::array<Word, 6> kAllWords = {Word::kLSL, Word::kRSR, Word::kLSR,
                                                  Word::kRSL, Word::kRLR, Word::kLRL};
const char* to_string(Word word);

// A piece of constant curvature: +1/rho for a left arc, -1/rho for a right
// arc, 0 for a straight line; its length is an arc length in metres (>= 0).
struct Piece {
  double curvature_per_m = 0.0;
  double length_m = 0.0;
};

// A Dubins path: start pose plus three pieces. This is also exactly the segment
// description the NMPC model takes as parameters.
struct Path {
  Pose start;
  Word word = Word::kLSL;
  double turning_radius_m = 1.0;
  std::array<Piece, 3> pieces{};

  double length_m() const { return pieces[0].length_m + pieces[1].length_m + pieces[2].length_m; }
  // The pose after driving `arc_length_m` along the path, clamped to [0, length].
  Pose pose_at(double arc_length_m) const;
  Pose end() const { return pose_at(length_m()); }
};

// The pose reached from `from` after `arc_length_m` on a circle of signed
// curvature `curvature_per_m`, in chord form: exact for arcs and straight
// lines alike (sinc(k s / 2) tends to 1 as k -> 0).
Pose advance(const Pose& from, double curvature_per_m, double arc_length_m);

// The shortest path from `from` to `to`. Throws std::invalid_argument when the
// radius is not a positive finite number or a pose is not finite.
Path shortest_path(const Pose& from, const Pose& to, double turning_radius_m);

// The path of one given word, or nothing when that word cannot connect the poses.
std::optional<Path> path_of_word(const Pose& from, const Pose& to, double turning_radius_m, Word word);

// The paths of all six words in kAllWords order, each as path_of_word gives
// it (to the bit), for the cost of one: the frame's sines and cosines are shared.
std::array<std::optional<Path>, 6> every_word(const Pose& from, const Pose& to, double turning_radius_m);

// Poses every `step_m` along the path, first the start and last the end.
std::vector<Pose> sample(const Path& path, double step_m = 0.05);

// Heading folded into [-pi, pi).
double wrap_angle(double angle_rad);

}  // namespace rumex::dubins
