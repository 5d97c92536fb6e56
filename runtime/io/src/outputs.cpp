#include "rumex/io/outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "csv_table.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::io {
namespace {

constexpr double kTwoPi = 6.283185307179586;

const char* phase_name(nmpc::Phase p) {
  switch (p) {
    case nmpc::Phase::kDriving: return "driving";
    case nmpc::Phase::kStopping: return "stopping";
    case nmpc::Phase::kDwelling: return "dwelling";
    case nmpc::Phase::kDone: return "done";
  }
  return "unknown";
}

nlohmann::ordered_json lon_lat(const geo::LocalFrame& frame, double x_m, double y_m) {
  const geo::LonLat p = lon_lat_for_files(frame, x_m, y_m);
  return {p.lon_deg, p.lat_deg};
}

}  // namespace

geo::LonLat lon_lat_for_files(const geo::LocalFrame& frame, double x_m, double y_m) {
  const geo::LonLat p = frame.to_lon_lat({x_m, y_m});
  return {std::round(p.lon_deg * 1e8) / 1e8, std::round(p.lat_deg * 1e8) / 1e8};
}

std::string tour_csv(const mission::Tour& tour, const mission::Field& field) {
  std::string out = "index,x,y,heading\n";
  for (std::size_t i = 0; i < tour.order.size(); ++i) {
    const dtsp::Weed& w = field.weeds[tour.order[i]];
    out += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", tour.order[i], w.x_m, w.y_m, tour.stops[i].heading_rad);
  }
  return out;
}

TourStops read_tour_csv(const std::filesystem::path& path, const mission::Field& field) {
  const detail::CsvTable table(path);
  const std::string columns = "the columns index, x, y and heading";
  const int ci = table.column("index", columns), cx = table.column("x", columns), cy = table.column("y", columns),
            ch = table.column("heading", columns);
  TourStops t;
  std::set<int> seen;
  for (const auto& row : table.rows()) {
    const double index = table.number(row, ci);
    if (index != std::floor(index) || index < 0 || index >= static_cast<double>(field.weeds.size()))
      throw InputError(fmt::format("{}: index {} is not a weed of the field (0 .. {})", table.where(row), index,
                                   field.weeds.size() - 1));
    const int i = static_cast<int>(index);
    if (!seen.insert(i).second) throw InputError(fmt::format("{}: weed {} is visited twice", table.where(row), i));
    const double x = table.number(row, cx), y = table.number(row, cy);
    if (std::hypot(x - field.weeds[i].x_m, y - field.weeds[i].y_m) > 1e-6)
      throw InputError(fmt::format("{}: weed {} is at ({}, {}) in the field, not at ({}, {})", table.where(row), i,
                                   field.weeds[i].x_m, field.weeds[i].y_m, x, y));
    const double heading = table.number(row, ch);
    // rumex writes headings in [0, 2 pi); beyond a turn either way is degrees, or garbage.
    if (std::fabs(heading) > kTwoPi + 1e-9)
      throw InputError(fmt::format("{}: heading {} rad is beyond one turn (|heading| <= 2 pi)", table.where(row), heading));
    t.order.push_back(i);
    t.stops.push_back({x, y, heading});
  }
  if (t.order.size() < 2) throw InputError(table.file() + ": a tour needs at least 2 weeds");
  return t;
}

std::string path_csv(const std::vector<dubins::Path>& segments, double step_m) {
  std::string out = "segment,s_m,x,y,heading\n";
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double length = segments[k].length_m();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_m)));
    for (int i = 0; i <= n; ++i) {
      const double s = length * i / n;
      const dubins::Pose p = segments[k].pose_at(s);
      out += fmt::format("{},{:.4f},{:.6f},{:.6f},{:.6f}\n", k, s, p.x_m, p.y_m, p.heading_rad);
    }
  }
  return out;
}

std::string log_csv(const sim::SimulationResult& run, const rumex_nlp* model) {
  std::string out = "t_s";
  const std::size_t nx = run.log.empty() ? 3 : run.log.front().state.size();
  const std::size_t nu = run.log.empty() ? 2 : run.log.front().input.size();
  // The module's own names where it gives them; else the pose (the first
  // three states of every OCP module) and numbers.
  const bool named_states = model && model->state_names && static_cast<std::size_t>(model->ode_nx) == nx;
  const bool named_inputs = model && model->input_names && static_cast<std::size_t>(model->ode_nu) == nu;
  constexpr const char* kPose[] = {"x", "y", "heading"};
  for (std::size_t i = 0; i < nx; ++i)
    out += named_states ? fmt::format(",{}", model->state_names[i])
           : i < 3      ? fmt::format(",{}", kPose[i])
                        : fmt::format(",state{}", i);
  for (std::size_t i = 0; i < nu; ++i)
    out += named_inputs ? fmt::format(",{}", model->input_names[i]) : fmt::format(",input{}", i);
  out += ",s,segment,phase,solve_ms,iterations,status,fallback,est_x,est_y,est_heading,measurement,event\n";
  for (const auto& row : run.log) {
    out += fmt::format("{:.2f}", row.t_s);
    for (double v : row.state) out += fmt::format(",{:.6f}", v);
    for (double v : row.input) out += fmt::format(",{:.6f}", v);
    out += fmt::format(",{:.6f},{},{},{:.3f},{},{},{}", row.s, row.segment, phase_name(row.phase),
                       row.solve_time_s * 1e3, row.iterations, row.status.empty() ? "-" : row.status,
                       row.fallback ? 1 : 0);
    for (std::size_t i = 0; i < 3; ++i) out += fmt::format(",{:.6f}", i < row.estimate.size() ? row.estimate[i] : 0.0);
    const char* event = nmpc::to_string(row.event);
    out += fmt::format(",{},{}\n", sim::to_string(row.measurement), *event ? event : "-");
  }
  return out;
}

std::string plan_geojson(const mission::Tour& tour, const geo::LocalFrame& frame, double step_m) {
  nlohmann::ordered_json features = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < tour.stops.size(); ++i) {
    const dubins::Pose& p = tour.stops[i];
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", lon_lat(frame, p.x_m, p.y_m)}}},
                        {"properties",
                         {{"role", "weed"},
                          {"sequence", i},
                          {"index", tour.order[i]},
                          {"heading_rad", p.heading_rad},
                          {"heading_frame", frame.crs() + " grid, counter-clockwise from east"}}}});
  }
  nlohmann::ordered_json line = nlohmann::ordered_json::array();
  for (const auto& segment : tour.driven_paths()) {
    const int n = std::max(1, static_cast<int>(std::ceil(segment.length_m() / step_m)));
    for (int i = (line.empty() ? 0 : 1); i <= n; ++i) {
      const dubins::Pose p = segment.pose_at(segment.length_m() * i / n);
      line.push_back(lon_lat(frame, p.x_m, p.y_m));
    }
  }
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
                      {"properties", {{"role", "path"}, {"length_m", tour.length_m}}}});
  const nlohmann::ordered_json doc{{"type", "FeatureCollection"}, {"features", features}};
  return doc.dump(1) + "\n";
}

std::string trajectory_geojson(const sim::SimulationResult& run, const geo::LocalFrame& frame) {
  nlohmann::ordered_json line = nlohmann::ordered_json::array();
  for (const auto& row : run.log) line.push_back(lon_lat(frame, row.state[0], row.state[1]));
  const nlohmann::ordered_json doc{
      {"type", "FeatureCollection"},
      {"features",
       {{{"type", "Feature"},
         {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
         {"properties", {{"role", "trajectory"}, {"driven_length_m", run.driven_length_m}}}}}}};
  return doc.dump(1) + "\n";
}

}  // namespace rumex::io
