// The exact pieces of free space on their own: where a piece is inside a disc
// or a capsule, and how close it comes to a point or a segment, against dense
// samples of the same piece.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "entry_spans.hpp"
#include "piece_distance.hpp"
#include "piece_shape.hpp"

using namespace rumex::freespace;
using rumex::dubins::Piece;
using rumex::dubins::Pose;
constexpr double kPi = std::numbers::pi;

namespace {

// Closed, so that a span from 0 holds the start: callers skip the points on a disc's edge.
bool in_spans(const Spans& spans, double s) {
  for (int i = 0; i < spans.size(); ++i)
    if (spans[i].begin_m <= s && s <= spans[i].end_m) return true;
  return false;
}

// A random straight or arc piece of up to 6 m, turning up to a full circle.
PieceShape random_piece(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-3.0, 3.0), heading(-kPi, kPi), length(0.0, 6.0), radius(0.3, 3.0);
  std::bernoulli_distribution straight(0.3), left(0.5);
  const Pose from{coord(rng), coord(rng), heading(rng)};
  double k = 0.0, l = length(rng);
  if (!straight(rng)) {
    const double r = radius(rng);
    k = (left(rng) ? 1.0 : -1.0) / r;
    l = std::min(l, 2.0 * kPi * r);
  }
  return make_piece_shape(from, Piece{k, l});
}

double distance_point_capsule(const Vec2& p, const Vec2& a, const Vec2& b) { return distance_point_segment(p, a, b); }

}  // namespace

TEST_CASE("a straight piece is inside a disc between the roots of the quadratic", "[freespace][geometry]") {
  const PieceShape piece = make_piece_shape(Pose{0.0, 0.0, 0.0}, Piece{0.0, 10.0});
  // Disc of radius 1 around (5, 0.6): |x - 5| < 0.8.
  const Spans spans = where_inside_disc(piece, Vec2(5.0, 0.6), 1.0);
  REQUIRE(spans.size() == 1);
  CHECK(spans[0].begin_m == Approx(4.2).margin(1e-12));
  CHECK(spans[0].end_m == Approx(5.8).margin(1e-12));
  // Tangent from outside: the open disc is never entered.
  CHECK(where_inside_disc(piece, Vec2(5.0, 1.0), 1.0).size() == 0);
}

TEST_CASE("a left quarter circle enters a disc at the angle the law of cosines gives", "[freespace][geometry]") {
  // Unit circle about the origin, from (1, 0) heading +y; a disc of radius 1 around (0, 1).
  const PieceShape arc = make_piece_shape(Pose{1.0, 0.0, kPi / 2.0}, Piece{1.0, kPi / 2.0});
  CHECK(arc.centre.norm() < 1e-15);
  // |p - c|^2 = 2 - 2 cos(phi - pi/2) < 1  <=>  phi > pi/2 - pi/3 = pi/6.
  CHECK(first_entry_disc(arc, Vec2(0.0, 1.0), 1.0) == Approx(kPi / 6.0).margin(1e-12));
}

TEST_CASE("the exact arc box holds every sample of the arc and touches its extremes", "[freespace][geometry]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const PieceShape piece = random_piece(rng);
    const Box box = piece.box();
    Box sampled = Box::around(piece.start, piece.start);
    for (double s = 0.0; s <= piece.length_m; s += 1e-3) sampled.include(piece.point_at(s));
    sampled.include(piece.end);
    CHECK(box.x_min <= sampled.x_min + 1e-12);
    CHECK(box.y_min <= sampled.y_min + 1e-12);
    CHECK(box.x_max >= sampled.x_max - 1e-12);
    CHECK(box.y_max >= sampled.y_max - 1e-12);
    // Samples every mm come within 1e-6 m (the sagitta of a mm) of the true extremes.
    CHECK(sampled.x_min - box.x_min < 1e-6);
    CHECK(box.x_max - sampled.x_max < 1e-6);
  }
}

TEST_CASE("disc and capsule spans agree with the samples inside them", "[freespace][geometry]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-3.0, 3.0), size(0.05, 1.5);
  int inside_samples = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const PieceShape piece = random_piece(rng);
    const Vec2 c(coord(rng), coord(rng)), d(coord(rng), coord(rng));
    const double rho = size(rng);
    const Spans disc = where_inside_disc(piece, c, rho);
    const double capsule_entry = first_entry_capsule(piece, c, d, rho);
    double first_sampled_in_capsule = Spans::kNever;
    for (double s = 0.0; s <= piece.length_m; s += 1e-3) {
      const Vec2 p = piece.point_at(s);
      const double margin = (p - c).norm() - rho;
      // Away from the disc's edge the spans and the sample must agree.
      if (std::fabs(margin) > 1e-9) CHECK(in_spans(disc, s) == (margin < 0.0));
      inside_samples += margin < 0.0;
      if (first_sampled_in_capsule == Spans::kNever && distance_point_capsule(p, c, d) < rho - 1e-9)
        first_sampled_in_capsule = s;
    }
    // The exact entry is never after a sample inside, and no more than a sample step before it.
    if (first_sampled_in_capsule != Spans::kNever) {
      CHECK(capsule_entry <= first_sampled_in_capsule);
      CHECK(capsule_entry > first_sampled_in_capsule - 1e-3 - 1e-9);
    }
    if (capsule_entry != Spans::kNever && capsule_entry + 2e-3 < piece.length_m) {
      // Just after the entry the point is inside (barring grazing entries shorter than 1 mm).
      const double depth = rho - distance_point_segment(piece.point_at(capsule_entry + 1e-9), c, d);
      CHECK(depth > -1e-8);
    }
  }
  CHECK(inside_samples > 1000);  // the trials did go inside
}

TEST_CASE("exact piece-to-segment and piece-to-point distances are the minima of dense samples",
          "[freespace][geometry]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  for (int trial = 0; trial < 300; ++trial) {
    const PieceShape piece = random_piece(rng);
    const Vec2 a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const double exact_segment = distance_piece_segment(piece, a, b);
    const double exact_point = distance_piece_point(piece, a);
    double sampled_segment = 1e9, sampled_point = 1e9;
    for (double s = 0.0; s <= piece.length_m + 5e-4; s += 1e-3) {
      const Vec2 p = piece.point_at(std::min(s, piece.length_m));
      sampled_segment = std::min(sampled_segment, distance_point_segment(p, a, b));
      sampled_point = std::min(sampled_point, (p - a).norm());
    }
    INFO("trial " << trial << ", arc " << piece.is_arc);
    // Samples can only miss the closest point, by at most half a step.
    CHECK(exact_segment <= sampled_segment + 1e-12);
    CHECK(exact_segment >= sampled_segment - 5e-4 - 1e-12);
    CHECK(exact_point <= sampled_point + 1e-12);
    CHECK(exact_point >= sampled_point - 5e-4 - 1e-12);
  }
}

TEST_CASE("a piece that turns less than 1e-7 rad is straight, and one that turns more than a circle is refused",
          "[freespace][geometry]") {
  CHECK_FALSE(make_piece_shape(Pose{}, Piece{1e-9, 10.0}).is_arc);
  CHECK(make_piece_shape(Pose{}, Piece{1e-3, 10.0}).is_arc);
  CHECK_THROWS_WITH(make_piece_shape(Pose{}, Piece{1.0, 7.0}), Catch::Contains("more than a full circle"));
  CHECK_THROWS_WITH(make_piece_shape(Pose{}, Piece{0.0, -1.0}), Catch::Contains("negative"));
}
