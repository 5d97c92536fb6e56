// Dubins shortest paths in the normalised frame: start at the origin heading
// alpha, goal at (d, 0) heading beta, unit turning radius (Shkel & Lumelsky's
// classification; the six closed forms below follow from the tangent
// constructions between the start and goal circles).
#include "rumex/dubins/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rumex::dubins {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Angle folded into [0, 2 pi). A turn that is 2 pi up to rounding is no turn:
// without this, identical poses could come out as a full circle.
double mod_two_pi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r > kTwoPi - 1e-10) r = 0.0;
  return r;
}

double sinc(double x) { return std::fabs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

// Turn angles (t, p, q) of a word in the normalised frame, or nothing.
struct Turns {
  double t, p, q;
};

// A pair of poses in the normalised frame, with the sines and cosines every
// word needs: computed once per pair, not once per word.
struct Frame {
  double d, alpha, beta, sa, sb, ca, cb, cab;
};

Frame normalised_frame(const Pose& from, const Pose& to, double rho) {
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  const double d = std::hypot(dx, dy) / rho;
  const double phi = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double alpha = mod_two_pi(from.heading_rad - phi), beta = mod_two_pi(to.heading_rad - phi);
  return {d, alpha, beta, std::sin(alpha), std::sin(beta), std::cos(alpha), std::cos(beta), std::cos(alpha - beta)};
}

std::optional<Turns> normalised_turns(Word word, const Frame& f) {
  const double d = f.d, alpha = f.alpha, beta = f.beta;
  const double sa = f.sa, sb = f.sb, ca = f.ca, cb = f.cb, cab = f.cab;
  switch (word) {
    case Word::kLSL: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
      if (p2 < -1e-12) return std::nullopt;
      const double theta = std::atan2(cb - ca, d + sa - sb);
      return Turns{mod_two_pi(theta - alpha), std::sqrt(std::max(p2, 0.0)), mod_two_pi(beta - theta)};
    }
    case Word::kRSR: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
      if (p2 < -1e-12) return std::nullopt;
      const double theta = std::atan2(ca - cb, d - sa + sb);
      return Turns{mod_two_pi(alpha - theta), std::sqrt(std::max(p2, 0.0)), mod_two_pi(theta - beta)};
    }
    case Word::kLSR: {
      const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
      if (p2 < -1e-12) return std::nullopt;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double theta = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      return Turns{mod_two_pi(theta - alpha), p, mod_two_pi(theta - beta)};
    }
    case Word::kRSL: {
      const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
      if (p2 < -1e-12) return std::nullopt;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double theta = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      return Turns{mod_two_pi(alpha - theta), p, mod_two_pi(beta - theta)};
    }
    case Word::kRLR: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
      if (std::fabs(c) > 1.0 + 1e-12) return std::nullopt;
      const double p = mod_two_pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = mod_two_pi(alpha - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
      return Turns{t, p, mod_two_pi(alpha - beta - t + p)};
    }
    case Word::kLRL: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
      if (std::fabs(c) > 1.0 + 1e-12) return std::nullopt;
      const double p = mod_two_pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = mod_two_pi(-alpha + std::atan2(cb - ca, d + sa - sb) + p / 2.0);
      return Turns{t, p, mod_two_pi(beta - alpha - t + p)};
    }
  }
  return std::nullopt;
}

// Curvature sign of each piece: +1 left, -1 right, 0 straight.
std::array<int, 3> turn_directions(Word word) {
  switch (word) {
    case Word::kLSL: return {1, 0, 1};
    case Word::kRSR: return {-1, 0, -1};
    case Word::kLSR: return {1, 0, -1};
    case Word::kRSL: return {-1, 0, 1};
    case Word::kRLR: return {-1, 1, -1};
    case Word::kLRL: return {1, -1, 1};
  }
  return {0, 0, 0};
}

void require_finite(const Pose& p, const char* what) {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.heading_rad))
    throw std::invalid_argument(std::string("Dubins path: ") + what + " pose is not finite");
}

void require_radius(double rho) {
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw std::invalid_argument("Dubins path: turning radius must be a positive number of metres, got " +
                                std::to_string(rho));
}

}  // namespace

const char* to_string(Word word) {
  switch (word) {
    case Word::kLSL: return "LSL";
    case Word::kRSR: return "RSR";
    case Word::kLSR: return "LSR";
    case Word::kRSL: return "RSL";
    case Word::kRLR: return "RLR";
    case Word::kLRL: return "LRL";
  }
  return "?";
}

double wrap_angle(double a) {
  const double r = std::fmod(a + std::numbers::pi, kTwoPi);
  return (r < 0.0 ? r + kTwoPi : r) - std::numbers::pi;
}

Pose advance(const Pose& from, double curvature_per_m, double arc_length_m) {
  const double half_turn = 0.5 * curvature_per_m * arc_length_m;
  const double chord = arc_length_m * sinc(half_turn);
  return {from.x_m + chord * std::cos(from.heading_rad + half_turn),
          from.y_m + chord * std::sin(from.heading_rad + half_turn),
          from.heading_rad + 2.0 * half_turn};
}

Pose Path::pose_at(double arc_length_m) const {
  double remaining = std::clamp(arc_length_m, 0.0, length_m());
  Pose pose = start;
  for (const Piece& piece : pieces) {
    const double along = std::min(remaining, piece.length_m);
    pose = advance(pose, piece.curvature_per_m, along);
    remaining -= along;
    if (remaining <= 0.0) break;
  }
  return pose;
}

namespace {

std::optional<Path> path_in_frame(const Pose& from, const Frame& frame, double rho, Word word) {
  const auto turns = normalised_turns(word, frame);
  if (!turns) return std::nullopt;
  Path path;
  path.start = from;
  path.word = word;
  path.turning_radius_m = rho;
  const auto directions = turn_directions(word);
  const double angles[3] = {turns->t, turns->p, turns->q};
  for (int i = 0; i < 3; ++i) path.pieces[i] = {directions[i] / rho, angles[i] * rho};
  return path;
}

}  // namespace

std::optional<Path> path_of_word(const Pose& from, const Pose& to, double rho, Word word) {
  require_finite(from, "start");
  require_finite(to, "goal");
  require_radius(rho);
  return path_in_frame(from, normalised_frame(from, to, rho), rho, word);
}

std::array<std::optional<Path>, 6> every_word(const Pose& from, const Pose& to, double rho) {
  require_finite(from, "start");
  require_finite(to, "goal");
  require_radius(rho);
  const Frame frame = normalised_frame(from, to, rho);
  std::array<std::optional<Path>, 6> paths;
  for (std::size_t i = 0; i < kAllWords.size(); ++i) paths[i] = path_in_frame(from, frame, rho, kAllWords[i]);
  return paths;
}

Path shortest_path(const Pose& from, const Pose& to, double rho) {
  std::optional<Path> best;
  for (const auto& candidate : every_word(from, to, rho))
    if (candidate && (!best || candidate->length_m() < best->length_m())) best = candidate;
  if (!best) throw std::logic_error("Dubins path: no word connects the poses (cannot happen: LSL or RSR always can)");
  return *best;
}

std::vector<Pose> sample(const Path& path, double step_m) {
  if (!(step_m > 0.0) || !std::isfinite(step_m))
    throw std::invalid_argument("Dubins sampling: step must be a positive number of metres");
  const double length = path.length_m();
  const auto steps = static_cast<std::size_t>(std::ceil(length / step_m - 1e-9));
  std::vector<Pose> poses;
  poses.reserve(steps + 1);
  for (std::size_t i = 0; i < steps; ++i) poses.push_back(path.pose_at(static_cast<double>(i) * step_m));
  poses.push_back(path.end());
  return poses;
}

}  // namespace rumex::dubins
