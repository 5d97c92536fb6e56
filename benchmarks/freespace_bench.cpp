// Free-space checks at field scale: a seeded 100 m x 100 m field with a notched
// fence, circle and polygon obstacles and weeds, and the Dubins paths between
// each weed and its nearest neighbours for every pair of headings. Reports
// checks per second and the fraction blocked, through the grid and without it
// (on every n-th path, which also checks that both give the same answers),
// and what sampling every 5 cm would have said on those paths.
//
//   freespace_bench [--weeds 2000] [--obstacles 200] [--neighbours 10] [--headings 4]
//                   [--robot-radius 0.3] [--turning-radius 0.5] [--brute-every 25] [--seed 2026]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rumex/freespace/free_space.hpp"
#include "obstacle_shapes.hpp"

using rumex::bench::star;
using namespace rumex::freespace;
using rumex::dubins::Path;
using rumex::dubins::Pose;
constexpr double kPi = std::numbers::pi;

namespace {

struct Options {
  int weeds = 2000, obstacles = 200, neighbours = 10, headings = 4, brute_every = 25;
  double robot_radius_m = 0.3, turning_radius_m = 0.5;
  unsigned seed = 2026;
};

double seconds_of(auto&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The fence: 100 m x 100 m with a V notch 40 m deep cut in from the north
// and a step in the east side. Half the obstacles are circles (0.2-1.5 m),
// a quarter convex polygons, a quarter stars.
FieldShapes make_field(const Options& o, std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(0.0, 100.0), size(0.2, 1.5), turn(0.0, 2.0 * kPi), inner(0.3, 0.7);
  std::uniform_int_distribution<int> corners(3, 8), points(3, 6);
  FieldShapes f;
  f.boundary = Polygon{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 70.0}, {85.0, 70.0}, {85.0, 100.0}, {60.0, 100.0},
                        {50.0, 60.0}, {40.0, 100.0}, {0.0, 100.0}}};
  for (int i = 0; i < o.obstacles; ++i) {
    const double x = coord(rng), y = coord(rng), r = size(rng);
    if (i % 2 == 0) f.circles.push_back({{x, y}, r});
    else if (i % 4 == 1) f.polygons.push_back(star(x, y, r, corners(rng), 1.0, turn(rng)));
    else f.polygons.push_back(star(x, y, r, 2 * points(rng), inner(rng), turn(rng)));
  }
  return f;
}

// Weeds where the robot can stand: uniform over the field, kept when clear.
std::vector<Point> make_weeds(const Options& o, const FreeSpace& space, std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  std::vector<Point> weeds;
  while (static_cast<int>(weeds.size()) < o.weeds) {
    const Point p{coord(rng), coord(rng)};
    if (space.clearance_m(p) >= 0.0) weeds.push_back(p);
  }
  return weeds;
}

// From each weed to each of its nearest neighbours, every heading pair.
std::vector<Path> make_paths(const Options& o, const std::vector<Point>& weeds) {
  std::vector<Path> paths;
  std::vector<std::pair<double, int>> by_distance(weeds.size());
  for (std::size_t i = 0; i < weeds.size(); ++i) {
    for (std::size_t j = 0; j < weeds.size(); ++j)
      by_distance[j] = {std::hypot(weeds[j].x_m - weeds[i].x_m, weeds[j].y_m - weeds[i].y_m), static_cast<int>(j)};
    std::partial_sort(by_distance.begin(), by_distance.begin() + o.neighbours + 1, by_distance.end());
    for (int n = 1; n <= o.neighbours; ++n) {
      const Point& a = weeds[i];
      const Point& b = weeds[static_cast<std::size_t>(by_distance[n].second)];
      for (int h0 = 0; h0 < o.headings; ++h0) {
        for (int h1 = 0; h1 < o.headings; ++h1) {
          paths.push_back(rumex::dubins::shortest_path(Pose{a.x_m, a.y_m, 2.0 * kPi * h0 / o.headings},
                                                       Pose{b.x_m, b.y_m, 2.0 * kPi * h1 / o.headings},
                                                       o.turning_radius_m));
        }
      }
    }
  }
  return paths;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) { std::cerr << "freespace_bench: " << arg << " needs a value\n"; return 2; }
    const std::string value = argv[++i];
    if (arg == "--weeds") o.weeds = std::stoi(value);
    else if (arg == "--obstacles") o.obstacles = std::stoi(value);
    else if (arg == "--neighbours") o.neighbours = std::stoi(value);
    else if (arg == "--headings") o.headings = std::stoi(value);
    else if (arg == "--robot-radius") o.robot_radius_m = std::stod(value);
    else if (arg == "--turning-radius") o.turning_radius_m = std::stod(value);
    else if (arg == "--brute-every") o.brute_every = std::stoi(value);
    else if (arg == "--seed") o.seed = static_cast<unsigned>(std::stoul(value));
    else { std::cerr << "freespace_bench: unknown option " << arg << "\n"; return 2; }
  }
  if (o.neighbours >= o.weeds || o.neighbours < 1 || o.headings < 1 || o.brute_every < 1) {
    std::cerr << "freespace_bench: needs 1 <= neighbours < weeds, headings >= 1, brute-every >= 1\n";
    return 2;
  }
  std::mt19937 rng(o.seed);
  const FieldShapes shapes = make_field(o, rng);
  std::size_t corners = shapes.boundary->corners.size();
  for (const Polygon& p : shapes.polygons) corners += p.corners.size();

  std::optional<FreeSpace> built;
  const double build_s = seconds_of([&] { built.emplace(shapes, o.robot_radius_m); });
  const FreeSpace& grid = *built;
  const FreeSpace brute(shapes, o.robot_radius_m, IndexOptions{false, 0.0});
  const std::vector<Point> weeds = make_weeds(o, grid, rng);
  const std::vector<Path> paths = make_paths(o, weeds);
  double metres = 0.0;
  for (const Path& p : paths) metres += p.length_m();

  std::size_t blocked = 0;
  const double free_s = seconds_of([&] {
    for (const Path& p : paths) blocked += !grid.is_free(p);
  });
  std::size_t contacts = 0;
  const double contact_s = seconds_of([&] {
    for (const Path& p : paths) contacts += grid.first_contact(p).has_value();
  });
  std::vector<const Path*> subset;
  for (std::size_t i = 0; i < paths.size(); i += static_cast<std::size_t>(o.brute_every)) subset.push_back(&paths[i]);
  std::size_t brute_blocked = 0, disagree = 0;
  const double brute_s = seconds_of([&] {
    for (const Path* p : subset) brute_blocked += !brute.is_free(*p);
  });
  for (const Path* p : subset) {
    const auto a = grid.first_contact(*p), b = brute.first_contact(*p);
    disagree += a.has_value() != b.has_value() ||
                (a && (a->arc_length_m != b->arc_length_m || a->feature != b->feature || a->index != b->index));
  }

  std::cout << fmt::format(
      "field: {} circles, {} polygons, {} fence and polygon corners; {} weeds; robot radius {} m, turning radius {} m\n"
      "grid built in {:.2f} ms; {} paths, mean length {:.2f} m\n\n",
      shapes.circles.size(), shapes.polygons.size(), corners, weeds.size(), o.robot_radius_m, o.turning_radius_m,
      1e3 * build_s, paths.size(), metres / static_cast<double>(paths.size()));
  std::cout << "| query | paths | blocked | seconds | checks per second | us per check |\n"
               "|---|---|---|---|---|---|\n";
  const auto row = [](const char* what, std::size_t n, std::size_t hit, double s) {
    std::cout << fmt::format("| {} | {} | {:.1f} % | {:.3f} | {:.0f} | {:.2f} |\n", what, n,
                             100.0 * static_cast<double>(hit) / static_cast<double>(n), s, static_cast<double>(n) / s,
                             1e6 * s / static_cast<double>(n));
  };
  row("is_free, grid", paths.size(), blocked, free_s);
  row("first_contact, grid", paths.size(), contacts, contact_s);
  row("is_free, every shape (no grid)", subset.size(), brute_blocked, brute_s);
  // What a 5 cm sampler (point clearances, every shape) would say on the same paths.
  std::vector<char> sampled_clear(subset.size(), 1);
  const double sampled_s = seconds_of([&] {
    for (std::size_t i = 0; i < subset.size(); ++i) {
      for (const Pose& q : rumex::dubins::sample(*subset[i], 0.05)) {
        if (grid.clearance_m(Point{q.x_m, q.y_m}) < 0.0) { sampled_clear[i] = 0; break; }
      }
    }
  });
  std::size_t sampled_blocked = 0, missed = 0, false_alarms = 0;
  for (std::size_t i = 0; i < subset.size(); ++i) {
    const bool exact_free = grid.is_free(*subset[i]);
    sampled_blocked += !sampled_clear[i];
    missed += sampled_clear[i] && !exact_free;
    false_alarms += !sampled_clear[i] && exact_free;
  }
  row("5 cm samples, point clearance over every shape", subset.size(), sampled_blocked, sampled_s);
  std::cout << fmt::format("\ngrid and no-grid answers differ on {} of {} paths\n", disagree, subset.size());
  std::cout << fmt::format("5 cm samples miss {} of the {} exactly blocked paths; {} sampled-blocked paths are free\n",
                           missed, brute_blocked, false_alarms);
  return disagree == 0 && false_alarms == 0 ? 0 : 1;
}
