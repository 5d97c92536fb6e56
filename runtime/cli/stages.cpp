#include "stages.hpp"

#include <fmt/format.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "rumex/io/outputs.hpp"
#include "loop_report.hpp"
#include "rumex/report/figures.hpp"
#include "start_pose.hpp"

namespace rumex::cli {
namespace {

using nlohmann::ordered_json;

std::vector<mission::Method> methods_of(const std::string& name) {
  if (name == "both") return {mission::Method::kCoupled, mission::Method::kDecoupled};
  if (name == "decoupled") return {mission::Method::kDecoupled};
  if (name == "euclidean") return {mission::Method::kEuclidean};
  if (name == "exact") return {mission::Method::kExact};
  return {mission::Method::kCoupled};
}

ordered_json stretches_json(const std::vector<mission::Stretch>& stretches) {
  ordered_json out = ordered_json::array();
  for (const auto& s : stretches)
    out.push_back({{"segment", s.segment}, {"from_m", s.from_m}, {"to_m", s.to_m}, {"x", s.first.x_m}, {"y", s.first.y_m}});
  return out;
}

ordered_json crossings_json(const mission::Field& field, const std::vector<mission::ObstacleCrossing>& crossings) {
  ordered_json out = ordered_json::array();
  for (const auto& c : crossings)
    out.push_back({{"obstacle", field.obstacles[c.obstacle].name},
                   {"segment", c.stretch.segment},
                   {"from_m", c.stretch.from_m},
                   {"to_m", c.stretch.to_m}});
  return out;
}

std::string describe_field(const PlanStage& s) {
  const mission::Field& f = s.loaded.field;
  std::string text = fmt::format("{}: {} weeds", s.field_path, f.weeds.size());
  if (!s.chosen.skipped.empty()) text += fmt::format(" ({} skipped)", s.chosen.skipped.size());
  if (!f.boundary.empty()) text += ", a boundary";
  if (!f.obstacles.empty()) text += fmt::format(", {} obstacle{}", f.obstacles.size(), f.obstacles.size() == 1 ? "" : "s");
  if (s.loaded.frame) text += fmt::format(" (projected to {})", s.loaded.frame->crs());
  return text;
}

// The tour with each stop's weed as the input's index, for the files: the
// plan and the drive work on the weeds left after skipping.
mission::Tour in_input_indices(mission::Tour tour, const std::vector<int>& input_index) {
  for (int& weed : tour.order) weed = input_index[weed];
  return tour;
}

ordered_json skipped_json(const ChosenWeeds& chosen) {
  ordered_json out = ordered_json::array();
  for (const SkippedWeed& w : chosen.skipped)
    out.push_back({{"index", w.weed}, {"where", chosen.input_where[w.weed]}, {"reason", w.reason}});
  return out;
}

}  // namespace

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(Clock::time_point t, double seconds) {
  return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::string phase_line(const std::vector<dtsp::PhaseSeconds>& phases) {
  std::string line;
  for (const dtsp::PhaseSeconds& p : phases) line += fmt::format("{}{} {:.2f} s", line.empty() ? "" : ", ", p.name, p.seconds);
  return line;
}

}  // namespace

double seconds_left(Clock::time_point t) { return std::chrono::duration<double>(t - Clock::now()).count(); }

void warn_if_over_limit(const PlanStage& stage, double time_limit_s, std::ostream& err) {
  const double wall_s = -seconds_left(stage.started);
  if (wall_s <= 1.1 * time_limit_s) return;
  // The floor: all but the phases that shrink with the limit (the bound's
  // ascent, the search and the refinement), the files' writing and the
  // figures' rendering after plan.json included.
  double shrinking_s = 0.0;
  std::string fixed;
  for (const dtsp::PhaseSeconds& p : stage.phases) {
    const std::string& name = p.name;  // (with --method both: "coupled: search", ...)
    const bool shrinks = name.ends_with("lower bound") || name.ends_with("turning bound") ||
                         name.ends_with("refine headings") ||
                         (name.ends_with("search") && !name.ends_with("first local search"));
    if (shrinks)
      shrinking_s += p.seconds;
    else if (p.seconds >= 0.1 * wall_s)
      fixed += fmt::format("{}{} {:.1f} s", fixed.empty() ? "" : ", ", name, p.seconds);
  }
  const double floor_s = wall_s - shrinking_s;
  if (floor_s > time_limit_s)
    err << fmt::format("rumex: planning took {:.1f} s for --time-limit {:g} s: on this field all but the search "
                       "takes {:.1f} s ({}), a floor no limit goes below\n",
                       wall_s, time_limit_s, floor_s, fixed.empty() ? "many small phases" : fixed);
  else
    err << fmt::format("rumex: planning took {:.1f} s for --time-limit {:g} s: the search and the refinement ran "
                       "over their shares (all else took {:.1f} s); please report it with the field\n",
                       wall_s, time_limit_s, floor_s);
}

PlanStage plan_stage(const std::string& field_path, const PlannerArgs& args, double robot_radius_m,
                     Progress& progress) {
  PlanStage stage;
  stage.started = Clock::now();
  const double limit_s = args.time_limit_s;
  stage.deadline = after(stage.started, limit_s);
  const Clock::time_point outputs_from = after(stage.started, (1.0 - kOutputShare) * limit_s);
  dtsp::PhaseClock clock;
  stage.field_path = field_path;
  stage.loaded = io::read_field(field_path, args.skip_unreachable ? io::WeedsOutside::kKeep : io::WeedsOutside::kRefuse);
  clock.end("read field");
  progress.show("checking which weeds the robot can reach", true);
  stage.chosen = choose_reachable_weeds(stage.loaded, args, robot_radius_m);
  check_start_pose(args.start, stage.loaded);
  clock.end("reachability");
  mission::PlanSettings settings = plan_settings(args);
  // The reference first: its Euclidean tour is every planner's start.
  progress.show("planning: Euclidean tour and lower bound", true);
  stage.reference = mission::reference_lengths(stage.loaded.field, kBoundShare * limit_s, &clock);
  settings.planner.euclidean_order = stage.reference.euclidean_order;
  const bool refines = args.refine > 0;
  // With two methods the baseline first: the coupled search takes what it
  // leaves, and tours[0], the one to drive, stays the coupled plan.
  std::vector<mission::Method> methods = methods_of(args.method);
  std::reverse(methods.begin(), methods.end());
  for (const mission::Method method : methods) {
    settings.planner.progress = [&progress, method](double elapsed_s, double best_m) {
      progress.show(fmt::format("planning ({}): {:.1f} s, best {:.2f} m", mission::to_string(method), elapsed_s, best_m));
    };
    progress.show(fmt::format("planning ({}): {}", mission::to_string(method), phase_line(clock.phases())), true);
    // The search takes what is left but the turning bound's, the
    // refinement's and the outputs' shares; the bound then ends where the
    // refinement's share begins, the refinement where the outputs' does.
    const double refine_s = refines ? kRefineShare * limit_s : 0.0;
    const double bound_s = stage.loaded.field.weeds.size() <= kTurningBoundShareUpTo ? kTurningBoundShare * limit_s : 0.0;
    settings.planner.time_limit_s = std::max(0.0, seconds_left(outputs_from) - refine_s - bound_s);
    settings.turning_bound = true;
    settings.held_karp_m = stage.reference.lower_bound_m;
    settings.turning_bound_deadline = after(outputs_from, -refine_s);
    settings.refine_deadline = outputs_from;
    stage.tours.push_back(mission::plan_field(stage.loaded.field, method, settings, robot_radius_m));
    std::vector<dtsp::PhaseSeconds> phases = stage.tours.back().phases;
    if (methods.size() > 1)  // which plan each phase belongs to
      for (dtsp::PhaseSeconds& p : phases) p.name = std::string(mission::to_string(method)) + ": " + p.name;
    clock.end_as(phases, methods.size() > 1 ? std::string(mission::to_string(method)) + ": planner" : "planner");
  }
  std::reverse(stage.tours.begin(), stage.tours.end());
  stage.phases = clock.phases();
  progress.show(fmt::format("planned: {}", phase_line(stage.phases)), true);
  progress.done();
  return stage;
}

PlanStage read_tour_stage(const std::string& tour_path, const std::string& field_path, const PlannerArgs& args,
                          double robot_radius_m) {
  PlanStage stage;
  stage.field_path = field_path;
  stage.loaded = io::read_field(field_path);
  io::check_weeds_clear_of_obstacles(stage.loaded, robot_radius_m);
  check_start_pose(args.start, stage.loaded);
  stage.chosen = every_weed(stage.loaded);
  const io::TourStops stops = io::read_tour_csv(tour_path, stage.loaded.field);
  if (stops.order.size() != stage.loaded.field.weeds.size())
    throw io::InputError(fmt::format("{}: the tour visits {} weeds, the field {} has {}", tour_path, stops.order.size(),
                                     field_path, stage.loaded.field.weeds.size()));
  mission::PlannedTour planned;
  planned.method = mission::Method::kCoupled;  // unknown: as written by `rumex plan`
  std::optional<dubins::Pose> start;
  if (args.open) {
    if (args.start.empty()) throw std::invalid_argument("--open needs --start X,Y,HEADING: where the path begins");
    start = dubins::Pose{args.start[0], args.start[1], args.start[2]};
  }
  planned.tour = mission::tour_through(stops.order, stops.stops, args.radius_m, start);
  // tour.csv holds the poses; the detours round what blocks them are found again, as `rumex plan` found them.
  mission::add_detours(stage.loaded.field, robot_radius_m, args.radius_m, planned.tour);
  mission::check_against_field(stage.loaded.field, robot_radius_m, planned);
  stage.tours.push_back(std::move(planned));
  stage.reference = mission::reference_lengths(stage.loaded.field);
  return stage;
}

void add_plan_files(PlanStage& stage, const PlannerArgs& args, OutputFolder& out) {
  dtsp::PhaseClock clock;
  const mission::Field& field = stage.loaded.field;
  const mission::PlannedTour& main = stage.tours.front();
  mission::Field input;  // the input's weeds, which tour.csv's indices refer to
  input.weeds = stage.chosen.input_weeds;
  ordered_json json{{"method", mission::to_string(main.method)},
                    {"length_m", main.tour.length_m},
                    {"euclidean_tour_m", stage.reference.euclidean_tour_m},
                    {"lower_bound_m", stage.reference.lower_bound_m},
                    {"ratio_to_lower_bound", main.tour.length_m / stage.reference.lower_bound_m},
                    {"turning_bound_m", main.turning_bound_m ? ordered_json(*main.turning_bound_m) : ordered_json()},
                    {"search_length_m", main.search_length_m},
                    {"search_ratio_to_turning_bound",
                     main.turning_bound_m ? ordered_json(main.search_length_m / *main.turning_bound_m) : ordered_json()},
                    {"seconds", main.seconds},
                    {"closed", main.tour.closed()},
                    {"weeds", field.weeds.size()},
                    {"skipped", skipped_json(stage.chosen)},
                    {"turning_radius_m", args.radius_m},
                    {"headings", args.headings},
                    {"refine_headings", main.fine_headings},
                    {"seed", args.seed},
                    {"geofence_breaches", stretches_json(main.outside_fence)},
                    {"obstacle_crossings", crossings_json(field, main.through_obstacles)}};
  for (std::size_t k = 1; k < stage.tours.size(); ++k) {
    const mission::PlannedTour& other = stage.tours[k];
    json[mission::to_string(other.method)] = {{"length_m", other.tour.length_m},
                                             {"seconds", other.seconds},
                                             {"geofence_breaches", stretches_json(other.outside_fence)}};
    out.add(fmt::format("tour_{}.csv", mission::to_string(other.method)),
            io::tour_csv(in_input_indices(other.tour, stage.chosen.input_index), input));
  }
  if (stage.loaded.frame) json["crs"] = stage.loaded.frame->crs();
  const mission::Tour input_tour = in_input_indices(main.tour, stage.chosen.input_index);
  out.add("tour.csv", io::tour_csv(input_tour, input));
  out.add("path.csv", io::path_csv(main.tour.driven_paths()));
  if (stage.loaded.frame) out.add("plan.geojson", io::plan_geojson(input_tour, *stage.loaded.frame));
  out.add("map.svg", report::map_figure(field, main, nullptr,
                                        fmt::format("{} tour: {:.2f} m ({:.3f} x lower bound)",
                                                    mission::to_string(main.method), main.tour.length_m,
                                                    main.tour.length_m / stage.reference.lower_bound_m)));
  if (stage.tours.size() == 2) out.add("planners.svg", report::planners_figure(field, stage.tours[0], stage.tours[1]));
  // Last, so that it holds its own phase; rendering the PNGs and writing
  // the files come after it (OutputFolder::write_all).
  clock.end("files and figures");
  stage.phases.insert(stage.phases.end(), clock.phases().begin(), clock.phases().end());
  json["time_limit_s"] = args.time_limit_s;
  ordered_json phases = ordered_json::array();
  for (const dtsp::PhaseSeconds& p : stage.phases) phases.push_back({{"phase", p.name}, {"seconds", p.seconds}});
  json["phase_seconds"] = phases;
  out.add("plan.json", json.dump(2) + "\n");
}

DriveStage drive_stage(const PlanStage& plan, const DriveArgs& args, const PlannerArgs& planner, Progress& progress) {
  check_start_pose(!planner.start.empty() ? planner.start : args.start, plan.loaded);
  mission::DriveSettings settings = drive_settings(args, planner);
  settings.progress = [&progress](const mission::DriveProgress& p) {
    progress.show(fmt::format("driving: {}/{} weeds, t = {:.1f} s simulated, mean solve {:.2f} ms", p.weeds_treated,
                              p.weeds_total, p.sim_time_s, p.mean_solve_ms));
  };
  const rumex_nlp& model = model_named(args.model);
  DriveStage stage;
  stage.drive = mission::drive_tour(model, plan.loaded.field, plan.tours.front().tour, settings);
  progress.done();
  stage.limits = mission::input_limits(model, settings.tuning);
  stage.metrics = mission::measure(plan.loaded.field, plan.tours.front(), plan.reference, stage.drive, stage.limits,
                                   args.tolerance_m, args.robot_radius_m);
  stage.throughput = mission::measure_throughput(model, stage.drive, stage.limits, args.dwell_s);
  return stage;
}

void add_drive_files(const PlanStage& plan, const DriveStage& stage, const DriveArgs& args, OutputFolder& out) {
  const mission::Metrics& m = stage.metrics;
  ordered_json json{{"tour_length_m", m.tour_length_m},
                    {"drive_length_m", m.drive_length_m},
                    {"euclidean_tour_m", m.euclidean_tour_m},
                    {"lower_bound_m", m.lower_bound_m},
                    {"weeds_total", m.weeds_total},
                    {"weeds_reached", m.weeds_reached},
                    {"weeds_missed", m.weeds_missed},
                    {"weeds_skipped", plan.chosen.skipped.size()},
                    {"max_final_error_m", m.max_final_error_m ? ordered_json(*m.max_final_error_m) : ordered_json()},
                    {"solve_median_ms", m.solve_median_ms},
                    {"solve_p99_ms", m.solve_p99_ms},
                    {"constraint_violations", m.constraint_violations},
                    {"solver_failures", m.solver_failures},
                    {"driven_length_m", m.driven_length_m},
                    {"simulated_time_s", m.sim_time_s},
                    {"finished", m.finished},
                    {"geofence_breaches", m.fence_breaches},
                    {"obstacle_crossings", m.obstacle_crossings},
                    {"samples_outside_fence", m.samples_outside_fence},
                    {"samples_in_obstacles", m.samples_in_obstacles},
                    {"trouble", trouble_json(m.trouble)},
                    {"time", time_json(stage.throughput, true)},
                    {"model", args.model},
                    {"linear_solver", args.linear_solver},
                    {"position_tolerance_m", args.tolerance_m}};
  ordered_json visits = ordered_json::array();
  for (const auto& v : stage.drive.result.visits) {
    const int weed = stage.drive.weed_of_segment[v.segment];
    visits.push_back({{"segment", v.segment},
                      {"weed", weed >= 0 ? plan.chosen.input_index[weed] : weed},
                      {"reached_at_s", v.reached_at_s},
                      {"treated_at_s", v.treated_at_s},
                      {"final_error_m", v.final_error_m},
                      {"tries", v.tries},
                      {"missed", v.missed}});
  }
  json["visits"] = visits;
  out.add("metrics.json", json.dump(2) + "\n");
  out.add("log.csv", io::log_csv(stage.drive.result, stage.limits.model));
  out.add("drive_path.csv", io::path_csv(stage.drive.segments));
  if (plan.loaded.frame) out.add("trajectory.geojson", io::trajectory_geojson(stage.drive.result, *plan.loaded.frame));
  const mission::PlannedTour& main = plan.tours.front();
  out.add("map.svg", report::map_figure(plan.loaded.field, main, &stage.drive,
                                        fmt::format("{} tour {:.2f} m and the NMPC closed loop: {}/{} weeds, max error "
                                                    "{:.3f} m",
                                                    mission::to_string(main.method), main.tour.length_m,
                                                    m.weeds_reached, m.weeds_total, m.max_final_error_m.value_or(0.0))));
  out.add("timeseries.svg", report::timeseries_figure(stage.drive.result, stage.limits));
}

std::string summary(const PlanStage& plan, const DriveStage* drive) {
  const double bound = plan.reference.lower_bound_m;
  std::string t = fmt::format("field           {}\n", describe_field(plan));
  t += fmt::format("{:<16}{:>10}  {:>13}  {:>8}\n", "", "length m", "x lower bound", "seconds");
  t += fmt::format("{:<16}{:>10.2f}  {:>13.3f}\n", "lower bound", bound, 1.0);
  const mission::PlannedTour& main = plan.tours.front();
  if (main.turning_bound_m)
    t += fmt::format("{:<16}{:>10.2f}  {:>13.3f}\n", fmt::format("turning, K={}", main.search_headings),
                     *main.turning_bound_m, *main.turning_bound_m / bound);
  t += fmt::format("{:<16}{:>10.2f}  {:>13.3f}\n", "Euclidean tour", plan.reference.euclidean_tour_m,
                   plan.reference.euclidean_tour_m / bound);
  for (const auto& tour : plan.tours) {
    t += fmt::format("{:<16}{:>10.2f}  {:>13.3f}  {:>8.2f}\n", mission::to_string(tour.method), tour.tour.length_m,
                     tour.tour.length_m / bound, tour.seconds);
    if (tour.turning_bound_m)
      t += fmt::format("                (its search's plan at K = {} headings: {:.2f} m, {:.3f} x the turning "
                       "bound, which no tour at those headings beats; finer headings may)\n",
                       tour.search_headings, tour.search_length_m, tour.search_length_m / *tour.turning_bound_m);
  }
  if (!main.tour.closed())
    t += "                (an open path from the start pose: the lower bound is for closed tours and bounds it "
         "only with its closing edge; the turning bound is the open path's own)\n";
  t += fmt::format("geofence        {}\n", plan.loaded.field.boundary.empty() ? std::string("no boundary given")
                                           : main.outside_fence.empty()
                                               ? std::string("the planned path keeps the robot's radius inside the boundary")
                                               : fmt::format("the robot's disc crosses the boundary in {} stretch(es)",
                                                             main.outside_fence.size()));
  if (!plan.loaded.field.obstacles.empty())
    t += fmt::format("obstacles       {}\n", main.through_obstacles.empty()
                                               ? std::string("the planned path keeps the robot's radius from every obstacle")
                                               : fmt::format("the planned path comes within the robot's radius of an "
                                                             "obstacle in {} stretch(es)",
                                                             main.through_obstacles.size()));
  if (drive) {
    const mission::Metrics& m = drive->metrics;
    t += fmt::format("closed loop     {}/{} weeds reached{}, {}, driven {:.1f} m in {:.1f} s{}\n", m.weeds_reached,
                     m.weeds_total, m.weeds_missed ? fmt::format(" ({} missed)", m.weeds_missed) : std::string(),
                     m.max_final_error_m ? fmt::format("max final error {:.3f} m", *m.max_final_error_m)
                                         : std::string("no weed treated"),
                     m.driven_length_m, m.sim_time_s, m.finished ? "" : " (stopped at the time limit)");
    t += recovered_line(m.trouble);
    if (!plan.loaded.field.boundary.empty() || !plan.loaded.field.obstacles.empty())
      t += fmt::format("driven path     {} samples across the fence, {} within an obstacle's clearance\n",
                       m.samples_outside_fence, m.samples_in_obstacles);
    t += time_line(drive->throughput, true);
    // A solve cut by the budget before its iterate was feasible is no
    // failure (the next one resumes it), but its prediction was not applied.
    const int cut_unapplied = m.solver_failures - m.trouble.solves_failed;
    t += fmt::format("solves          median {:.2f} ms, p99 {:.2f} ms, {} failed{}\n", m.solve_median_ms,
                     m.solve_p99_ms, m.trouble.solves_failed,
                     cut_unapplied > 0 ? fmt::format(", {} cut before they were feasible (the previous prediction "
                                                     "applied)", cut_unapplied)
                                       : std::string());
    t += fmt::format("constraints     {}\n", m.constraint_violations == 0
                                                 ? std::string("violations: none")
                                                 : fmt::format("violated at {} samples", m.constraint_violations));
  }
  return t;
}

std::string shortfall(const mission::Metrics& m, int never_seen, int false_visited, bool must_finish) {
  std::vector<std::string> why;
  const int expected = m.weeds_total - never_seen;
  if (m.weeds_reached != expected)
    why.push_back(fmt::format("{} of {} weeds not reached within tolerance{}", expected - m.weeds_reached, expected,
                              never_seen ? fmt::format(" ({} more never came into view)", never_seen) : ""));
  if (false_visited) why.push_back(fmt::format("{} false weed(s) stopped on", false_visited));
  if (m.constraint_violations) why.push_back(fmt::format("a limit broken at {} samples", m.constraint_violations));
  if (m.samples_outside_fence) why.push_back(fmt::format("{} samples across the fence", m.samples_outside_fence));
  if (m.samples_in_obstacles)
    why.push_back(fmt::format("{} samples within an obstacle's clearance", m.samples_in_obstacles));
  if (must_finish && !m.finished) why.push_back("stopped at the time limit");
  if (why.empty()) return "";
  std::string line = "rumex: exit 3: " + why.front();
  for (std::size_t i = 1; i < why.size(); ++i) line += "; " + why[i];
  return line + "\n";
}

int exit_code(const std::string& shortfall, std::ostream& err) {
  err << shortfall;
  return shortfall.empty() ? 0 : 3;
}

}  // namespace rumex::cli
