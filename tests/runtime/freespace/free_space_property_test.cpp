// FreeSpace on seeded random fields (an L-shaped fence, circles, convex and
// non-convex polygons) and random Dubins paths: the exact answers against
// 1 mm samples, a bisection on the clearance, and a pass over every shape.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "../../support/sanitized.hpp"
#include "rumex/freespace/free_space.hpp"

using namespace rumex::freespace;
using rumex::dubins::Path;
using rumex::dubins::Pose;
constexpr double kPi = std::numbers::pi;

namespace {

// A polygon around `centre`: `corners` points at equal angle steps, every
// other one pulled in to `inner` of the radius (1: convex and regular; < 1: a star).
Polygon star(Point centre, double radius_m, int corners, double inner, double turn_rad) {
  Polygon p;
  for (int i = 0; i < corners; ++i) {
    const double a = turn_rad + 2.0 * kPi * i / corners;
    const double r = (i % 2 == 1) ? inner * radius_m : radius_m;
    p.corners.push_back({centre.x_m + r * std::cos(a), centre.y_m + r * std::sin(a)});
  }
  return p;
}

// 20 m x 20 m with the top-right quarter cut away, and obstacles scattered in it.
FieldShapes random_field(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(0.0, 20.0), size(0.2, 1.5), turn(0.0, 2.0 * kPi), inner(0.3, 0.7);
  std::uniform_int_distribution<int> corners(3, 7), star_points(3, 6);
  FieldShapes f;
  f.boundary = Polygon{{{0.0, 0.0}, {20.0, 0.0}, {20.0, 10.0}, {10.0, 10.0}, {10.0, 20.0}, {0.0, 20.0}}};
  for (int i = 0; i < 6; ++i) f.circles.push_back({{coord(rng), coord(rng)}, size(rng)});
  for (int i = 0; i < 4; ++i)
    f.polygons.push_back(star({coord(rng), coord(rng)}, size(rng), corners(rng), 1.0, turn(rng)));
  for (int i = 0; i < 4; ++i)
    f.polygons.push_back(star({coord(rng), coord(rng)}, size(rng), 2 * star_points(rng), inner(rng), turn(rng)));
  return f;
}

// A shortest Dubins path of up to ~8 m between random poses, mostly inside the fence.
Path random_path(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-0.5, 20.5), step(-5.0, 5.0), heading(-kPi, kPi), rho(0.4, 1.5);
  const Pose from{coord(rng), coord(rng), heading(rng)};
  const Pose to{from.x_m + step(rng), from.y_m + step(rng), heading(rng)};
  return rumex::dubins::shortest_path(from, to, rho(rng));
}

double point_clearance(const FreeSpace& space, const Path& path, double s) {
  const Pose p = path.pose_at(s);
  return space.clearance_m(Point{p.x_m, p.y_m});
}

}  // namespace

TEST_CASE("exact checks agree with 1 mm samples: a free path samples free, and the closest approach is within 1 mm",
          "[freespace][property]") {
  std::mt19937 rng(2026);
  int free_paths = 0, blocked_paths = 0;
  const int trials = rumex::test::cases(60, 20);  // per field
  for (int field = 0; field < 4; ++field) {
    const double r = 0.1 + 0.2 * field;
    const FreeSpace space(random_field(rng), r);
    for (int trial = 0; trial < trials; ++trial) {
      const Path path = random_path(rng);
      const double exact = space.clearance_m(path);
      const bool free = space.is_free(path);
      // The sampled closest approach, with distance 0 inside (as clearance_m(path) counts it).
      double sampled = std::numeric_limits<double>::infinity();
      for (double s = 0.0; s <= path.length_m(); s += 1e-3)
        sampled = std::min(sampled, std::max(point_clearance(space, path, s), -r));
      sampled = std::min(sampled, std::max(point_clearance(space, path, path.length_m()), -r));
      INFO("field " << field << ", trial " << trial << ", exact " << exact << ", sampled " << sampled);
      // Samples never come closer than the exact minimum, and the nearest one is at most 0.5 mm away.
      CHECK(sampled >= exact - 1e-9);
      CHECK(sampled <= exact + 5e-4 + 1e-9);
      if (free) CHECK(sampled >= -1e-9);
      // Two independent exact computations (entry spans, closest points) agree on the verdict.
      if (std::fabs(exact) > 1e-7) CHECK(free == (exact > 0.0));
      (free ? free_paths : blocked_paths) += 1;
    }
  }
  // Both kinds were tested, each in over a sixth of the trials.
  CHECK(free_paths > 4 * trials / 6);
  CHECK(blocked_paths > 4 * trials / 6);
}

TEST_CASE("the first contact is where a bisection on the clearance finds the robot disc first touching",
          "[freespace][property]") {
  std::mt19937 rng(17);
  int contacts = 0;
  for (int field = 0; field < 4; ++field) {
    const FreeSpace space(random_field(rng), 0.35);
    for (int trial = 0; trial < 80; ++trial) {
      const Path path = random_path(rng);
      const auto contact = space.first_contact(path);
      // The first 1 mm sample that is in contact, then bisect back to the last clear point.
      double hi = -1.0;
      for (double s = 0.0; s <= path.length_m(); s += 1e-3) {
        if (point_clearance(space, path, s) < 0.0) { hi = s; break; }
      }
      INFO("field " << field << ", trial " << trial);
      if (hi < 0.0) {
        // Sampling finds nothing: any exact contact is a graze shorter than a sample step.
        if (contact) CHECK(space.clearance_m(path) > -1e-6);
        continue;
      }
      REQUIRE(contact);
      ++contacts;
      if (hi == 0.0) {
        CHECK(contact->arc_length_m == 0.0);
        continue;
      }
      double lo = hi - 1e-3;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (point_clearance(space, path, mid) < 0.0 ? hi : lo) = mid;
      }
      CHECK(contact->arc_length_m == Approx(hi).margin(1e-7));
    }
  }
  CHECK(contacts > 60);
}

TEST_CASE("the grid gives the same answers as a pass over every shape, at any cell size", "[freespace][property]") {
  std::mt19937 rng(99);
  for (int field = 0; field < 3; ++field) {
    const FieldShapes shapes = random_field(rng);
    const double r = 0.25 + 0.25 * field;
    const FreeSpace brute(shapes, r, IndexOptions{false, 0.0});
    const FreeSpace fine(shapes, r, IndexOptions{true, 0.3});
    const FreeSpace automatic(shapes, r);
    const FreeSpace coarse(shapes, r, IndexOptions{true, 7.0});
    for (int trial = 0; trial < 500; ++trial) {
      const Path path = random_path(rng);
      const auto expected = brute.first_contact(path);
      const bool expected_free = brute.is_free(path);
      CHECK(expected_free == !expected.has_value());
      for (const FreeSpace* space : {&fine, &automatic, &coarse}) {
        const auto got = space->first_contact(path);
        REQUIRE(got.has_value() == expected.has_value());
        CHECK(space->is_free(path) == expected_free);
        if (!got) continue;
        CHECK(got->arc_length_m == expected->arc_length_m);
        CHECK(got->feature == expected->feature);
        CHECK(got->index == expected->index);
      }
    }
  }
}

TEST_CASE("a path's first contact is the first contact of its pieces in turn", "[freespace][property]") {
  std::mt19937 rng(5);
  const FreeSpace space(random_field(rng), 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const Path path = random_path(rng);
    std::optional<Contact> chained;
    Pose pose = path.start;
    double offset = 0.0;
    for (const auto& piece : path.pieces) {
      if (auto c = space.first_contact(pose, piece)) {
        chained = Contact{offset + c->arc_length_m, c->feature, c->index};
        break;
      }
      offset += piece.length_m;
      pose = rumex::dubins::advance(pose, piece.curvature_per_m, piece.length_m);
    }
    const auto whole = space.first_contact(path);
    REQUIRE(whole.has_value() == chained.has_value());
    if (whole) CHECK(whole->arc_length_m == Approx(chained->arc_length_m).margin(1e-12));
  }
}

TEST_CASE("two threads querying one FreeSpace get the answers one thread gets", "[freespace][threads]") {
  std::mt19937 rng(31);
  const FreeSpace space(random_field(rng), 0.3);
  std::vector<Path> paths;
  for (int i = 0; i < 2000; ++i) paths.push_back(random_path(rng));
  std::vector<std::optional<Contact>> alone(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) alone[i] = space.first_contact(paths[i]);
  std::vector<std::optional<Contact>> together(paths.size());
  const FreeSpace copy = space;  // copies share the built grid
  auto half = [&](const FreeSpace& s, std::size_t parity) {
    for (std::size_t i = parity; i < paths.size(); i += 2) together[i] = s.first_contact(paths[i]);
  };
  std::thread other(half, std::cref(copy), 1);
  half(space, 0);
  other.join();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    REQUIRE(alone[i].has_value() == together[i].has_value());
    if (alone[i]) CHECK(alone[i]->arc_length_m == together[i]->arc_length_m);
  }
}
