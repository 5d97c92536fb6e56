// Writes the bundled fields of data/ (see data/README.md): all synthetic and
// seeded, so that this program re-creates them byte for byte (a test checks).
//
//   make_bundled_fields OUT_DIR
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/freespace/free_space.hpp"
#include "rumex/geo/local_frame.hpp"
#include "rumex/io/atomic_file.hpp"
#include "rumex/io/outputs.hpp"

using namespace rumex;
using nlohmann::ordered_json;

namespace {

// The south-west corner of the 20 m x 60 m weed area (illustrative: rural
// land near Kiel, Germany; nothing here was surveyed).
constexpr geo::LonLat kCorner{10.0479, 54.2953};

std::string csv(const std::vector<dtsp::Weed>& weeds) {
  std::string out = "x,y\n";
  for (const auto& w : weeds) out += fmt::format("{:.3f},{:.3f}\n", w.x_m, w.y_m);
  return out;
}

ordered_json position(const geo::LocalFrame& frame, double x, double y) {
  const geo::LonLat p = io::lon_lat_for_files(frame, x, y);  // as rumex's own outputs
  return {p.lon_deg, p.lat_deg};
}

ordered_json ring(const geo::LocalFrame& frame, const std::vector<std::pair<double, double>>& corners) {
  ordered_json r = ordered_json::array();
  for (const auto& [x, y] : corners) r.push_back(position(frame, x, y));
  r.push_back(r.front());  // GeoJSON rings close on their first position
  return ordered_json::array({r});
}

std::string meadow_geojson(const std::vector<dtsp::Weed>& weeds) {
  const geo::LocalFrame frame(kCorner);
  ordered_json features = ordered_json::array();
  features.push_back({{"type", "Feature"},
                      {"properties", {{"role", "boundary"}, {"name", "meadow fence"}}},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", ring(frame, {{-3, -3}, {23, -3}, {23, 63}, {-3, 63}})}}}});
  features.push_back({{"type", "Feature"},
                      {"properties", {{"role", "obstacle"}, {"name", "oak"}, {"radius", 0.7}}},
                      {"geometry", {{"type", "Point"}, {"coordinates", position(frame, -2.0, 44.0)}}}});
  features.push_back(
      {{"type", "Feature"},
       {"properties", {{"role", "obstacle"}, {"name", "water trough"}}},
       {"geometry",
        {{"type", "Polygon"}, {"coordinates", ring(frame, {{21.4, 12.0}, {22.4, 12.0}, {22.4, 14.5}, {21.4, 14.5}})}}}});
  for (std::size_t i = 0; i < weeds.size(); ++i)
    features.push_back({{"type", "Feature"},
                        {"properties", {{"name", fmt::format("dock {}", i)}}},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(frame, weeds[i].x_m, weeds[i].y_m)}}}});
  const ordered_json doc{{"type", "FeatureCollection"}, {"features", features}};
  return doc.dump(1) + "\n";
}

// The paddock: what a real pasture looks like to the planner. An L-shaped
// fence (the farmyard takes the north-east corner), a row of six trees, a
// trough, a kidney-shaped pond, and docks where docks grow: along the fence,
// around the trees, and scattered. Local metres from the south-west corner.
struct Paddock {
  std::vector<std::pair<double, double>> fence{{0, 0}, {40, 0}, {40, 20}, {22, 20}, {22, 35}, {0, 35}};
  std::vector<std::pair<double, double>> trees{{6, 10}, {10, 10}, {14, 10}, {18, 10}, {22, 10}, {26, 10}};
  double tree_radius_m = 0.5;
  std::vector<std::pair<double, double>> trough{{33, 3}, {35.5, 3}, {35.5, 4}, {33, 4}};
  std::vector<std::pair<double, double>> pond{{5, 24}, {10, 23}, {13, 25}, {12, 29}, {9, 27.5}, {6, 30}, {4, 28}};
};

// A seeded generator whose numbers do not depend on the standard library's
// distributions (those may differ between implementations): splitmix64.
class Seeded {
 public:
  explicit Seeded(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

std::vector<dtsp::Weed> paddock_weeds(const Paddock& paddock) {
  // Where a dock may be: the robot (0.3 m) must stand on it with a margin.
  freespace::FieldShapes shapes;
  shapes.boundary.emplace();
  for (const auto& [x, y] : paddock.fence) shapes.boundary->corners.push_back({x, y});
  for (const auto& [x, y] : paddock.trees) shapes.circles.push_back({{x, y}, paddock.tree_radius_m});
  for (const auto* polygon : {&paddock.trough, &paddock.pond}) {
    shapes.polygons.emplace_back();
    for (const auto& [x, y] : *polygon) shapes.polygons.back().corners.push_back({x, y});
  }
  const freespace::FreeSpace free_space(shapes, 0.5);
  Seeded random(2026);
  std::vector<dtsp::Weed> weeds;
  auto add_if_free = [&](double x, double y) {
    const double x3 = std::round(x * 1e3) / 1e3, y3 = std::round(y * 1e3) / 1e3;
    if (free_space.clearance_m(freespace::Point{x3, y3}) < 0.0) return false;
    for (const auto& w : weeds)
      if (std::hypot(w.x_m - x3, w.y_m - y3) < 0.4) return false;  // one dock, not two on one root
    weeds.push_back({x3, y3});
    return true;
  };
  // Along the fence: 0.6-1.2 m inside a random edge.
  const auto& f = paddock.fence;
  for (int placed = 0; placed < 30;) {
    const auto k = static_cast<std::size_t>(random.uniform(0, static_cast<double>(f.size())));
    const auto [ax, ay] = f[std::min(k, f.size() - 1)];
    const auto [bx, by] = f[(std::min(k, f.size() - 1) + 1) % f.size()];
    const double t = random.uniform(0.05, 0.95), inset = random.uniform(0.6, 1.2), length = std::hypot(bx - ax, by - ay);
    // The fence runs counter-clockwise: the inside is on the left.
    const double nx = -(by - ay) / length, ny = (bx - ax) / length;
    placed += add_if_free(ax + t * (bx - ax) + inset * nx, ay + t * (by - ay) + inset * ny);
  }
  // Around the trees: 1-2 m from a trunk, in the shade where the grass is thin.
  for (int placed = 0; placed < 25;) {
    const auto k = static_cast<std::size_t>(random.uniform(0, static_cast<double>(paddock.trees.size())));
    const auto [tx, ty] = paddock.trees[std::min(k, paddock.trees.size() - 1)];
    const double angle = random.uniform(0, 2 * M_PI), distance = random.uniform(1.0, 2.0);
    placed += add_if_free(tx + distance * std::cos(angle), ty + distance * std::sin(angle));
  }
  // Scattered over the rest.
  // The two draws in sequence: as arguments of one call their order was
  // unspecified (g++ drew y first, clang x, and the field differed). y first
  // keeps data/paddock.geojson as g++ wrote it.
  for (int placed = 0; placed < 45;) {
    const double y = random.uniform(0, 35);
    const double x = random.uniform(0, 40);
    placed += add_if_free(x, y);
  }
  return weeds;
}

std::string paddock_geojson() {
  const Paddock paddock;
  const geo::LocalFrame frame(kCorner);
  ordered_json features = ordered_json::array();
  features.push_back({{"type", "Feature"},
                      {"properties", {{"role", "boundary"}, {"name", "paddock fence"}}},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", ring(frame, paddock.fence)}}}});
  for (std::size_t i = 0; i < paddock.trees.size(); ++i)
    features.push_back({{"type", "Feature"},
                        {"properties", {{"role", "obstacle"}, {"name", fmt::format("ash {}", i + 1)}, {"radius", paddock.tree_radius_m}}},
                        {"geometry",
                         {{"type", "Point"}, {"coordinates", position(frame, paddock.trees[i].first, paddock.trees[i].second)}}}});
  features.push_back({{"type", "Feature"},
                      {"properties", {{"role", "obstacle"}, {"name", "trough"}}},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", ring(frame, paddock.trough)}}}});
  features.push_back({{"type", "Feature"},
                      {"properties", {{"role", "obstacle"}, {"name", "pond"}}},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", ring(frame, paddock.pond)}}}});
  const std::vector<dtsp::Weed> weeds = paddock_weeds(paddock);
  for (std::size_t i = 0; i < weeds.size(); ++i)
    features.push_back({{"type", "Feature"},
                        {"properties", {{"name", fmt::format("dock {}", i)}}},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(frame, weeds[i].x_m, weeds[i].y_m)}}}});
  const ordered_json doc{{"type", "FeatureCollection"}, {"features", features}};
  return doc.dump(1) + "\n";
}

// Three decimals in the CSV: the GeoJSON is made from the same rounded weeds.
std::vector<dtsp::Weed> rounded(std::vector<dtsp::Weed> weeds) {
  for (auto& w : weeds) w = {std::round(w.x_m * 1e3) / 1e3, std::round(w.y_m * 1e3) / 1e3};
  return weeds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_bundled_fields OUT_DIR\n";
    return 2;
  }
  const std::filesystem::path dir(argv[1]);
  std::filesystem::create_directories(dir);
  const auto paper_like = rounded(dtsp::uniform_field(150, 20.0, 60.0, 2025));
  io::write_file_atomically(dir / "paper_like_150.csv", csv(paper_like));
  io::write_file_atomically(dir / "meadow.geojson", meadow_geojson(paper_like));
  io::write_file_atomically(dir / "small_field.csv", csv(rounded(dtsp::uniform_field(12, 6.0, 8.0, 7))));
  io::write_file_atomically(dir / "paddock.geojson", paddock_geojson());
  return 0;
}
