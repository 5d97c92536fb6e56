// Dubins paths against an independent reference, and the properties every
// shortest path must have.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "rumex/dubins/dubins.hpp"

using namespace rumex::dubins;
constexpr double kPi = std::numbers::pi;

namespace {

struct ReferencePair {
  Pose from, to;
  double rho, length;
};

// tests/data/dubins_reference.csv: 1000 pose pairs with lengths computed by an
// independent Dubins library (accurate to about 1e-7).
std::vector<ReferencePair> reference_pairs() {
  std::ifstream in(RUMEX_TEST_DATA_DIR "/dubins_reference.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "x0,y0,th0,x1,y1,th1,rho,length");
  std::vector<ReferencePair> pairs;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    ReferencePair p;
    fields >> p.from.x_m >> p.from.y_m >> p.from.heading_rad >> p.to.x_m >> p.to.y_m >> p.to.heading_rad >> p.rho >>
        p.length;
    REQUIRE(fields);
    pairs.push_back(p);
  }
  return pairs;
}

double distance(const Pose& a, const Pose& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

void check_reaches(const Path& path, const Pose& to) {
  const Pose end = path.end();
  CHECK(distance(end, to) <= 1e-9 * std::max(1.0, path.length_m()));
  CHECK(std::fabs(wrap_angle(end.heading_rad - to.heading_rad)) <= 1e-9);
}

}  // namespace

TEST_CASE("lengths agree with the 1000 reference pairs to 1e-6", "[dubins]") {
  std::map<Word, int> words;
  for (const auto& p : reference_pairs()) {
    const Path path = shortest_path(p.from, p.to, p.rho);
    INFO("from (" << p.from.x_m << ", " << p.from.y_m << ", " << p.from.heading_rad << ") to (" << p.to.x_m << ", "
                  << p.to.y_m << ", " << p.to.heading_rad << "), rho " << p.rho << ", word " << to_string(path.word));
    CHECK(std::fabs(path.length_m() - p.length) <= 1e-6);
    check_reaches(path, p.to);
    ++words[path.word];
  }
  CHECK(words.size() == 6);  // the reference exercises every word, CCC included
}

TEST_CASE("reversal identity: D(a, b) = D(b + pi, a + pi)", "[dubins][property]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> position(-3.0, 3.0), angle(-kPi, kPi), radius(0.2, 2.0);
  for (int i = 0; i < 2000; ++i) {
    const Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    const double rho = radius(rng);
    const Pose a_back{a.x_m, a.y_m, a.heading_rad + kPi}, b_back{b.x_m, b.y_m, b.heading_rad + kPi};
    CHECK(shortest_path(a, b, rho).length_m() == Approx(shortest_path(b_back, a_back, rho).length_m()).epsilon(1e-9));
  }
}

TEST_CASE("a Dubins path is never shorter than the straight line and reaches its goal", "[dubins][property]") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> position(-2.0, 2.0), angle(-kPi, kPi), radius(0.1, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    const Path path = shortest_path(a, b, radius(rng));
    CHECK(path.length_m() >= distance(a, b) - 1e-12);
    check_reaches(path, b);
    // Every other word that connects the poses is at least as long.
    for (Word w : kAllWords)
      if (auto other = path_of_word(a, b, path.turning_radius_m, w)) CHECK(other->length_m() >= path.length_m() - 1e-12);
  }
}

TEST_CASE("degenerate and near-degenerate poses", "[dubins][robustness]") {
  const double rho = 0.5;
  SECTION("identical poses need no motion") {
    const Pose p{1.0, 2.0, 0.3};
    CHECK(shortest_path(p, p, rho).length_m() == 0.0);
    const Pose same_modulo_turn{1.0, 2.0, 0.3 + 2 * kPi};
    CHECK(shortest_path(p, same_modulo_turn, rho).length_m() <= 1e-9);
  }
  SECTION("same point, opposite heading: the classic CCC loop of 7 pi rho / 3") {
    // Arcs of pi/3, 5 pi/3 and pi/3: the circles' centres form an equilateral triangle.
    const Path path = shortest_path({0, 0, 0}, {0, 0, kPi}, rho);
    CHECK(path.length_m() == Approx(7.0 * kPi * rho / 3.0).epsilon(1e-12));
    CHECK((path.word == Word::kLRL || path.word == Word::kRLR));
    check_reaches(path, {0, 0, kPi});
  }
  SECTION("close poses, where CCC words win") {
    const Path path = shortest_path({0, 0, 0}, {0.4, 0.0, kPi}, rho);
    CHECK((path.word == Word::kLRL || path.word == Word::kRLR));
    check_reaches(path, {0.4, 0.0, kPi});
  }
  SECTION("straight ahead is a straight line") {
    const Path path = shortest_path({0, 0, 0.5}, {3 * std::cos(0.5), 3 * std::sin(0.5), 0.5}, rho);
    CHECK(path.length_m() == Approx(3.0).epsilon(1e-12));
  }
  SECTION("headings near +-pi") {
    for (double eps : {0.0, 1e-12, 1e-9, 1e-6}) {
      const Pose a{0, 0, kPi - eps}, b{-3, 0, -kPi + eps};
      const Path path = shortest_path(a, b, rho);
      CHECK(path.length_m() == Approx(3.0).margin(1e-5));
      check_reaches(path, b);
    }
  }
}

TEST_CASE("sampled paths are continuous, respect the curvature bound and end on the goal", "[dubins][sampling]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(-2.0, 2.0), angle(-kPi, kPi);
  const double rho = 0.5, step = 0.05;
  for (int i = 0; i < 200; ++i) {
    const Pose a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    const Path path = shortest_path(a, b, rho);
    const auto poses = sample(path, step);
    REQUIRE(poses.size() >= 2);
    CHECK(distance(poses.front(), a) == 0.0);
    CHECK(distance(poses.back(), b) <= 1e-9);
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const double ds = distance(poses[k - 1], poses[k]);
      CHECK(ds <= step + 1e-12);  // a chord is never longer than its arc
      const double turn = std::fabs(poses[k].heading_rad - poses[k - 1].heading_rad);
      CHECK(turn <= step / rho + 1e-12);  // heading changes at most 1/rho per metre
    }
  }
}

TEST_CASE("bad input is refused with a clear message", "[dubins][errors]") {
  CHECK_THROWS_WITH(shortest_path({0, 0, 0}, {1, 1, 0}, 0.0), Catch::Contains("turning radius"));
  CHECK_THROWS_WITH(shortest_path({0, 0, 0}, {1, 1, 0}, -1.0), Catch::Contains("turning radius"));
  CHECK_THROWS_WITH(shortest_path({0, 0, 0}, {1, 1, 0}, std::nan("")), Catch::Contains("turning radius"));
  CHECK_THROWS_WITH(shortest_path({std::nan(""), 0, 0}, {1, 1, 0}, 1.0), Catch::Contains("start pose is not finite"));
  CHECK_THROWS_WITH(sample(shortest_path({0, 0, 0}, {1, 1, 0}, 1.0), 0.0), Catch::Contains("step"));
}

TEST_CASE("every_word gives each word's path exactly as path_of_word does", "[dubins]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-5.0, 5.0), turn(-4.0, 4.0);
  for (int i = 0; i < 500; ++i) {
    const Pose a{coord(rng), coord(rng), turn(rng)}, b{coord(rng), coord(rng), turn(rng)};
    const auto all = rumex::dubins::every_word(a, b, 0.7);
    for (std::size_t w = 0; w < rumex::dubins::kAllWords.size(); ++w) {
      const auto one = rumex::dubins::path_of_word(a, b, 0.7, rumex::dubins::kAllWords[w]);
      REQUIRE(one.has_value() == all[w].has_value());
      if (!one) continue;
      for (int k = 0; k < 3; ++k) {
        CHECK(one->pieces[k].length_m == all[w]->pieces[k].length_m);
        CHECK(one->pieces[k].curvature_per_m == all[w]->pieces[k].curvature_per_m);
      }
    }
  }
}
