// Writes the bundled fields of data/ (see data/README.md): all synthetic and
// seeded, so that this program re-creates them byte for byte (a test checks).
//
//   make_bundled_fields OUT_DIR
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rumex/dtsp/synthetic_fields.hpp"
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
  return 0;
}
