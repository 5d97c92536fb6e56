#include "rumex/report/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rumex/report/svg.hpp"

namespace rumex::report {
namespace {

const Style kWeed = Style("#1b7a1b", 0.8).filled("#3cb043");
const Style kPlan("#d62728", 2.2);
const Style kDriven("#1f5fbf", 1.0);
const Style kObstacle = Style("#555", 1.0).filled("#bbbbbb").faded(0.9);
const Style kFence = Style("#7a5c00", 1.4).dashed("6 4");
constexpr double kTimeSeriesWindow_s = 120.0;

Style line(const char* color, double width) { return Style(color, width); }

std::vector<XY> sampled(const std::vector<dubins::Path>& segments, double step_m) {
  std::vector<XY> out;
  for (const auto& s : segments) {
    const int n = std::max(1, static_cast<int>(std::ceil(s.length_m() / step_m)));
    for (int i = 0; i <= n; ++i) {
      const dubins::Pose p = s.pose_at(s.length_m() * i / n);
      out.push_back({p.x_m, p.y_m});
    }
  }
  return out;
}

// Everything a map shows, for its bounds.
std::vector<XY> extent(const mission::Field& field, const std::vector<XY>& path) {
  std::vector<XY> all = path;
  for (const auto& w : field.weeds) all.push_back({w.x_m, w.y_m});
  for (const auto& p : field.boundary) all.push_back({p.x_m, p.y_m});
  for (const auto& o : field.obstacles) {
    all.push_back({o.center.x_m - o.radius_m, o.center.y_m - o.radius_m});
    all.push_back({o.center.x_m + o.radius_m, o.center.y_m + o.radius_m});
  }
  return all;
}

void draw_field(Axes& axes, const mission::Field& field, double star_px) {
  if (!field.boundary.empty()) {
    std::vector<XY> ring;
    for (const auto& p : field.boundary) ring.push_back({p.x_m, p.y_m});
    axes.polygon(ring, kFence);
  }
  for (const auto& o : field.obstacles) {
    if (o.outline.empty()) {
      axes.circle({o.center.x_m, o.center.y_m}, o.radius_m, kObstacle);
    } else {
      std::vector<XY> ring;
      for (const auto& p : o.outline) ring.push_back({p.x_m, p.y_m});
      axes.polygon(ring, kObstacle);
    }
  }
  for (const auto& w : field.weeds) axes.star({w.x_m, w.y_m}, star_px, kWeed);
}

// The planned tour as red arrows: the path, with an arrowhead every `spacing_m`.
void draw_tour(Axes& axes, const mission::Tour& tour, double spacing_m) {
  const std::vector<dubins::Path> driven = tour.driven_paths();
  const std::vector<XY> path = sampled(driven, 0.05);
  axes.polyline(path, kPlan);
  for (const auto& segment : driven) {
    const double length = segment.length_m();
    const int heads = std::max(1, static_cast<int>(length / spacing_m));
    for (int i = 1; i <= heads; ++i) {
      const double s = length * (i - 0.5) / heads;
      const dubins::Pose a = segment.pose_at(std::max(0.0, s - 0.05)), b = segment.pose_at(std::min(length, s + 0.05));
      axes.arrow({a.x_m, a.y_m}, {b.x_m, b.y_m}, 9.0, kPlan);
    }
  }
}

Box map_box(const mission::Field& field, const std::vector<XY>& path) { return bounds(extent(field, path), 1.0); }

}  // namespace

std::string map_figure(const mission::Field& field, const mission::PlannedTour& planned, const mission::Drive* drive,
                       const std::string& title) {
  const std::vector<XY> path = sampled(planned.tour.driven_paths(), 0.05);
  const Box world = map_box(field, path);
  // Pixel size follows the field's shape; at least 640 px wide so titles fit.
  const double aspect = (world.y1 - world.y0) / (world.x1 - world.x0);
  const double plot_w = aspect > 1.0 ? std::max(640.0, 1000.0 / aspect) : 1000.0;
  const double plot_h = aspect > 1.0 ? 1000.0 : std::max(300.0, 1000.0 * aspect);
  std::vector<Axes::LegendEntry> legend{{"weed", kWeed, true}, {"planned Dubins tour (arrows: direction)", kPlan}};
  if (drive) legend.push_back({"NMPC closed loop", kDriven});
  if (!field.obstacles.empty()) legend.push_back({"obstacle", kObstacle});
  if (!field.boundary.empty()) legend.push_back({"geofence", kFence});
  const double legend_h = 17.0 * static_cast<double>((legend.size() + 1) / 2);
  SvgDocument doc(plot_w + 90, plot_h + 110 + legend_h);
  Axes axes(doc, {60, 60 + plot_w, 50, 50 + plot_h}, world, true);
  const auto split = title.find(": ");
  axes.frame(split == std::string::npos ? title : title.substr(0, split), "x (m)", "y (m)",
             split == std::string::npos ? "" : title.substr(split + 2));
  draw_field(axes, field, 6.0);
  draw_tour(axes, planned.tour, 2.0);
  if (drive) {
    std::vector<XY> trajectory;
    for (const auto& row : drive->result.log) trajectory.push_back({row.state[0], row.state[1]});
    axes.polyline(trajectory, kDriven);
  }
  axes.legend_below(legend);
  return doc.str();
}

std::string planners_figure(const mission::Field& field, const mission::PlannedTour& coupled,
                            const mission::PlannedTour& decoupled) {
  std::vector<XY> both = sampled(coupled.tour.driven_paths(), 0.05);
  const std::vector<XY> other = sampled(decoupled.tour.driven_paths(), 0.05);
  both.insert(both.end(), other.begin(), other.end());
  const Box world = map_box(field, both);
  const double aspect = (world.y1 - world.y0) / (world.x1 - world.x0);
  const double plot_w = aspect > 1.0 ? std::clamp(900.0 / aspect, 300.0, 560.0) : 560.0;
  const double plot_h = aspect > 1.0 ? 900.0 : std::max(280.0, 560.0 * aspect);
  SvgDocument doc(2 * plot_w + 170, plot_h + 80);
  int panel = 0;
  for (const mission::PlannedTour* planned : {&coupled, &decoupled}) {
    const double x0 = 60 + panel * (plot_w + 85);
    Axes axes(doc, {x0, x0 + plot_w, 35, 35 + plot_h}, world, true);
    axes.frame(fmt::format("{}: {:.2f} m", mission::to_string(planned->method), planned->tour.length_m), "x (m)",
               "y (m)");
    draw_field(axes, field, 4.5);
    draw_tour(axes, planned->tour, 1.5);
    ++panel;
  }
  return doc.str();
}

std::string timeseries_figure(const sim::SimulationResult& run, const mission::InputLimits& limits) {
  // Panels: the ground speed, each of the model's inputs (named and bounded
  // by the module), s-bar, the solve time.
  const std::size_t nu = run.log.empty() ? 0 : run.log.front().input.size();
  const std::size_t nx = run.log.empty() ? 0 : run.log.front().state.size();
  // The module's names and ODE only where they fit the log.
  const rumex_nlp* model = limits.model && static_cast<std::size_t>(limits.model->ode_nx) == nx &&
                                   static_cast<std::size_t>(limits.model->ode_nu) == nu
                               ? limits.model
                               : nullptr;
  const int panels = 3 + static_cast<int>(nu);
  const double plot_w = 1000, plot_h = 150, gap = 70;
  SvgDocument doc(plot_w + 110, panels * (plot_h + gap) + 20);
  std::vector<XY> speed, s, solve;
  std::vector<std::vector<XY>> inputs(nu);
  double t_end = 1.0, solve_max = 1.0, speed_max = 0.1;
  std::vector<double> rate(model ? static_cast<std::size_t>(model->ode_nx) : 0),
      work(model ? static_cast<std::size_t>(std::max(model->work_size, 1)) : 0);
  // A long run is unreadable at this width: show its first two minutes.
  const double run_end = run.log.empty() ? 0.0 : run.log.back().t_s;
  const double window = std::min(run_end, kTimeSeriesWindow_s);
  for (std::size_t k = 0; k < run.log.size(); ++k) {
    const sim::LogRow& row = run.log[k];
    if (row.t_s > window) break;
    // The speed the model gives the state under the applied input (its ODE);
    // without a model, from the next sample's position.
    double ground = 0.0;
    if (model && model->ode) {
      model->ode(row.state.data(), row.input.data(), rate.data(), work.data());
      ground = std::hypot(rate[0], rate[1]);
    } else if (k + 1 < run.log.size()) {
      const sim::LogRow& next = run.log[k + 1];
      ground = std::hypot(next.state[0] - row.state[0], next.state[1] - row.state[1]) / (next.t_s - row.t_s);
    }
    speed.push_back({row.t_s, ground});
    speed_max = std::max(speed_max, ground);
    for (std::size_t i = 0; i < nu; ++i) inputs[i].push_back({row.t_s, row.input[i]});
    s.push_back({row.t_s, row.s});
    if (row.iterations > 0) solve.push_back({row.t_s, row.solve_time_s * 1e3});  // not the held samples
    t_end = std::max(t_end, row.t_s);
    solve_max = std::max(solve_max, row.solve_time_s * 1e3);
  }
  const Style limit = Style("#888", 1.0).dashed("5 4");
  auto panel = [&](int k, Box world) {
    const double y0 = 35 + k * (plot_h + gap);
    return Axes(doc, {70, 70 + plot_w, y0, y0 + plot_h}, world, false);
  };
  {
    Axes a = panel(0, {0, t_end, -0.05 * speed_max, 1.45 * speed_max});  // room for the legend
    a.frame(window < run_end ? fmt::format("ground speed (the first {:.0f} s of {:.0f} s)", window, run_end)
                             : "ground speed",
            "t (s)", "m/s");
    a.polyline(speed, line("#1f5fbf", 1.2));
    a.legend({{"speed", line("#1f5fbf", 1.2)}});
  }
  for (std::size_t i = 0; i < nu; ++i) {
    // The input's box from the module, where it has one.
    const std::string name = model && model->input_names ? model->input_names[i] : fmt::format("input {}", i);
    const std::string unit = model && model->input_units ? model->input_units[i] : "";
    const double lower = i < limits.lower.size() ? limits.lower[i] : -INFINITY;
    const double upper = i < limits.upper.size() ? limits.upper[i] : INFINITY;
    double low = 0.0, high = 0.0;
    for (const XY& p : inputs[i]) low = std::min(low, p.y), high = std::max(high, p.y);
    if (std::isfinite(lower)) low = std::min(low, lower);
    if (std::isfinite(upper)) high = std::max(high, upper);
    const double span = std::max(high - low, 1e-3);
    Axes a = panel(1 + static_cast<int>(i), {0, t_end, low - 0.1 * span, high + 0.6 * span});
    a.frame(fmt::format("input {}", name), "t (s)", unit.empty() ? name : fmt::format("{} ({})", name, unit));
    if (std::isfinite(upper)) a.horizontal(upper, limit);
    if (std::isfinite(lower)) a.horizontal(lower, limit);
    a.polyline(inputs[i], line("#1f5fbf", 1.2));
    a.legend({{name, line("#1f5fbf", 1.2)}, {"limits", limit}});
  }
  {
    Axes a = panel(1 + static_cast<int>(nu), {0, t_end, -0.05, 1.05});
    a.frame("artificial reference s-bar on the current segment", "t (s)", "s-bar");
    a.polyline(s, line("#2ca02c", 1.2));
  }
  {
    Axes a = panel(2 + static_cast<int>(nu), {0, t_end, 0.0, 1.1 * solve_max});
    a.frame("solve time per NMPC step (held samples, on a weed, need none)", "t (s)", "ms");
    // One line per stretch of consecutive solves: no lines across the holds.
    std::vector<XY> stretch;
    for (std::size_t i = 0; i < solve.size(); ++i) {
      if (i > 0 && solve[i].x - solve[i - 1].x > 0.15) {
        a.polyline(stretch, line("#9467bd", 0.8));
        stretch.clear();
      }
      stretch.push_back(solve[i]);
    }
    a.polyline(stretch, line("#9467bd", 0.8));
  }
  return doc.str();
}

}  // namespace rumex::report
