// Detour properties on seeded fields: every found chain is free, joins its
// ends, is no shorter than the plain Dubins path; answers repeat to the bit,
// also from many threads sharing one FreeSpace.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "rumex/detour/detour.hpp"

using namespace rumex::detour;
using rumex::dubins::Pose;
using rumex::freespace::Circle;
using rumex::freespace::FieldShapes;
using rumex::freespace::FreeSpace;
using rumex::freespace::Point;
using rumex::freespace::Polygon;
constexpr double kPi = std::numbers::pi;

namespace {

constexpr double kRobotRadius_m = 0.3, kRho_m = 0.5;

// A 20 m field with a notch in its north side, 12 circles and 6 triangles.
FieldShapes seeded_field(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(1.0, 19.0), size(0.2, 1.2), turn(0.0, 2.0 * kPi);
  FieldShapes f;
  f.boundary = Polygon{{{0, 0}, {20, 0}, {20, 20}, {12, 20}, {10, 12}, {8, 20}, {0, 20}}};
  for (int i = 0; i < 12; ++i) f.circles.push_back(Circle{{coord(rng), coord(rng)}, size(rng)});
  for (int i = 0; i < 6; ++i) {
    const double x = coord(rng), y = coord(rng), r = size(rng), a = turn(rng);
    Polygon p;
    for (int c = 0; c < 3; ++c)
      p.corners.push_back({x + r * std::cos(a + 2.0 * kPi * c / 3.0), y + r * std::sin(a + 2.0 * kPi * c / 3.0)});
    f.polygons.push_back(p);
  }
  return f;
}

struct Query {
  Pose from, to;
};

// Pose pairs 2-6 m apart where the robot can stand, most with the plain path blocked.
std::vector<Query> seeded_queries(const FreeSpace& space, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.5, 19.5), reach(2.0, 6.0), turn(0.0, 2.0 * kPi);
  std::vector<Query> queries;
  while (static_cast<int>(queries.size()) < count) {
    const Pose a{coord(rng), coord(rng), turn(rng)};
    const double d = reach(rng), dir = turn(rng);
    const Pose b{a.x_m + d * std::cos(dir), a.y_m + d * std::sin(dir), turn(rng)};
    if (space.clearance_m(Point{a.x_m, a.y_m}) >= 0.0 && space.clearance_m(Point{b.x_m, b.y_m}) >= 0.0)
      queries.push_back({a, b});
  }
  return queries;
}

bool same_bits(const Detour& a, const Detour& b) {
  if (a.status != b.status || a.paths.size() != b.paths.size() || a.expansions != b.expansions) return false;
  if (!(a.length_m == b.length_m)) return false;
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    if (a.paths[i].word != b.paths[i].word) return false;
    for (int k = 0; k < 3; ++k)
      if (a.paths[i].pieces[k].length_m != b.paths[i].pieces[k].length_m ||
          a.paths[i].pieces[k].curvature_per_m != b.paths[i].pieces[k].curvature_per_m)
        return false;
  }
  return true;
}

}  // namespace

TEST_CASE("every detour found on seeded fields is free, joins its poses and is no shorter than plain Dubins",
          "[detour]") {
  std::size_t found = 0, detoured = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const FreeSpace space(seeded_field(seed), kRobotRadius_m);
    for (const Query& q : seeded_queries(space, 100 + seed, 40)) {
      const Detour d = find_detour(space, q.from, q.to, kRho_m);
      const auto plain = rumex::dubins::shortest_path(q.from, q.to, kRho_m);
      if (!d.found()) {
        CHECK(d.paths.empty());
        CHECK_FALSE(space.is_free(plain));
        continue;
      }
      ++found;
      detoured += d.paths.size() > 1 || !space.is_free(plain);
      const Pose end = d.paths.back().end();
      CHECK(std::hypot(end.x_m - q.to.x_m, end.y_m - q.to.y_m) < 1e-9);
      CHECK(std::fabs(rumex::dubins::wrap_angle(end.heading_rad - q.to.heading_rad)) < 1e-9);
      CHECK(d.paths.front().start.x_m == q.from.x_m);
      CHECK(d.paths.front().start.y_m == q.from.y_m);
      double sum_m = 0.0;
      for (std::size_t i = 0; i < d.paths.size(); ++i) {
        CHECK(space.is_free(d.paths[i]));
        if (i > 0) {
          const Pose a = d.paths[i - 1].end(), b = d.paths[i].start;
          CHECK(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) < 1e-9);
        }
        sum_m += d.paths[i].length_m();
      }
      CHECK(d.length_m == Approx(sum_m).epsilon(1e-12));
      CHECK(d.length_m >= plain.length_m() - 1e-9);
      if (space.is_free(plain)) CHECK(d.length_m == plain.length_m());
    }
  }
  CHECK(found >= 90);     // of 120: the rest start or end facing a wall
  CHECK(detoured >= 30);  // enough blocked edges to mean something
}

TEST_CASE("the same query gives the same detour to the bit, from any number of threads at once",
          "[detour][threads]") {
  const FreeSpace space(seeded_field(7), kRobotRadius_m);
  const std::vector<Query> queries = seeded_queries(space, 77, 24);
  std::vector<Detour> serial;
  for (const Query& q : queries) serial.push_back(find_detour(space, q.from, q.to, kRho_m));
  for (std::size_t i = 0; i < queries.size(); ++i)
    CHECK(same_bits(serial[i], find_detour(space, queries[i].from, queries[i].to, kRho_m)));

  constexpr int kThreads = 4;
  std::vector<std::vector<Detour>> parallel(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Each thread walks the queries from a different place, so that they overlap in time.
      for (std::size_t k = 0; k < queries.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t) * 5) % queries.size();
        parallel[t].push_back(find_detour(space, queries[i].from, queries[i].to, kRho_m));
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (std::size_t k = 0; k < queries.size(); ++k)
      CHECK(same_bits(parallel[t][k], serial[(k + static_cast<std::size_t>(t) * 5) % queries.size()]));
}
