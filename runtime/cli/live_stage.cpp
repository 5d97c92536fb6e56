#include "live_stage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "loop_report.hpp"
#include "rumex/io/outputs.hpp"
#include "rumex/mission/metrics.hpp"
#include "rumex/report/figures.hpp"

namespace rumex::cli {
namespace {

using mission::percentile;
using nlohmann::ordered_json;

// Of one background search, which its rounds end (so that runs stay seeded):
// this only keeps a slow machine moving; a leg at walking pace takes some
// seconds.
constexpr double kImproveLimit_s = 10.0;

std::vector<double> latencies_ms(const mission::LiveDrive& live, mission::LiveEventKind kind) {
  std::vector<double> ms;
  for (const mission::LiveEvent& e : live.log)
    if (e.kind == kind) ms.push_back(e.latency_ms);
  return ms;
}

// The wall times of the control steps that solved, of the samples a
// background search ran beside (or did not): the same run's two halves.
struct StepTimes {
  std::size_t count = 0;
  double median_ms = 0.0, p99_ms = 0.0;
};
StepTimes step_times(const mission::LiveDrive& live, bool beside_search) {
  std::vector<double> ms;
  for (std::size_t i = 0; i < live.result.log.size(); ++i)
    if (live.result.log[i].iterations > 0 && live.beside_search.at(i) == beside_search)
      ms.push_back(1e3 * live.result.log[i].step_time_s);
  return {ms.size(), percentile(ms, 0.5), percentile(ms, 0.99)};
}

ordered_json step_times_json(const StepTimes& times) {
  return {{"steps", times.count}, {"median_ms", times.median_ms}, {"p99_ms", times.p99_ms}};
}

// True weeds the robot knew of (on the map or seen on the way) and never
// stopped on: the run ended first (its time limit), or the robot could not
// stand there. With the visited and the never seen they make up the field.
int weeds_not_visited(const mission::LiveDrive& live) {
  std::set<int> visited;
  for (int index : live.visited_true)
    if (index >= 0) visited.insert(index);
  return live.result.weeds_total - static_cast<int>(visited.size()) - live.never_seen;
}

}  // namespace

LiveStage live_stage(const PlanStage& plan, const DiscoveryArgs& discovery_args, const DriveArgs& drive_args,
                     const PlannerArgs& planner_args, Progress& progress) {
  mission::DriveSettings settings = drive_settings(drive_args, planner_args);
  mission::PlanSettings planning = plan_settings(planner_args);
  const rumex_nlp& model = model_named(drive_args.model);
  progress.show("driving a field known in part, re-planning on the way", true);
  LiveStage stage;
  std::optional<mission::BackgroundSearch> improve;
  if (discovery_args.improve_rounds > 0) {
    improve = mission::BackgroundSearch{planning.planner, discovery_args.improve_every};
    dtsp::PlanOptions& search = improve->options;
    search.rounds = discovery_args.improve_rounds;
    // One tour's kicks, ended by --improve-rounds: a population would end
    // by its generations, which a leg of a few seconds does not hold.
    search.population = 0;
    search.removal_rounds = 20 * static_cast<int>(plan.loaded.field.weeds.size());
    // Ended by its rounds, so that the run stays seeded (each search is
    // waited for at a weed); the limit only keeps a slow machine moving.
    search.time_limit_s = kImproveLimit_s;
    search.progress = nullptr;
  }
  std::optional<mission::ExplorationSettings> explore;
  if (discovery_args.explore) {
    explore.emplace();
    if (discovery_args.explore_budget_m) explore->budget_m = *discovery_args.explore_budget_m;
  }
  stage.live =
      mission::drive_live(model, plan.loaded.field, discovery(discovery_args), planning, settings, improve, explore);
  progress.done();
  stage.limits = mission::input_limits(model, settings.tuning);
  // The true field's metrics: a drive whose k-th segment ends on the k-th
  // true weed visited (the false ones are counted apart).
  mission::Drive as_driven;
  as_driven.result = stage.live.result;
  as_driven.result.visits.clear();
  for (std::size_t k = 0; k < stage.live.visited_true.size(); ++k) {
    if (stage.live.visited_true[k] < 0) continue;
    nmpc::WeedVisit v = stage.live.result.visits[k];
    v.segment = static_cast<int>(as_driven.weed_of_segment.size());
    as_driven.weed_of_segment.push_back(stage.live.visited_true[k]);
    as_driven.result.visits.push_back(v);
  }
  stage.metrics = mission::measure(plan.loaded.field, stage.live.first_plan, plan.reference, as_driven, stage.limits,
                                   drive_args.tolerance_m, drive_args.robot_radius_m);
  stage.throughput = mission::measure_throughput(model, as_driven, stage.limits, drive_args.dwell_s);
  stage.offline_plan_m = plan.tours.front().tour.length_m;
  stage.background_search = improve.has_value();
  stage.exploration = explore.has_value();
  return stage;
}

void add_live_files(const PlanStage& plan, const LiveStage& stage, OutputFolder& out) {
  const mission::LiveDrive& live = stage.live;
  const int on_map = static_cast<int>(live.map.weeds.size());
  // Weeds as the input numbers them; a false one as "false".
  auto input_weed = [&](int id) {
    const int index = id < on_map ? live.map.true_index[id] : live.added[id - on_map];
    return index >= 0 ? std::to_string(plan.chosen.input_index[index]) : std::string("false");
  };
  std::ostringstream csv;
  csv << "t_s,event,weed_id,input_weed,latency_ms,length_before_m,length_after_m\n";
  for (const mission::LiveEvent& e : live.log)
    csv << fmt::format("{:.1f},{},{},{},{:.4f},{:.3f},{:.3f}\n", e.t_s, mission::to_string(e.kind), e.weed_id,
                       input_weed(e.weed_id), e.latency_ms, e.length_before_m, e.length_after_m);
  out.add("replan.csv", csv.str());

  const mission::Metrics& m = stage.metrics;
  const std::vector<double> add_ms = latencies_ms(live, mission::LiveEventKind::kAdded);
  const auto count = [&](mission::LiveEventKind kind) {
    return std::count_if(live.log.begin(), live.log.end(), [&](const mission::LiveEvent& e) { return e.kind == kind; });
  };
  const auto false_on_map = std::count(live.map.true_index.begin(), live.map.true_index.end(), -1);
  ordered_json json{{"weeds_total", m.weeds_total},
                    {"weeds_skipped", plan.chosen.skipped.size()},
                    {"weeds_on_map", on_map - false_on_map},
                    {"false_on_map", false_on_map},
                    {"weeds_hidden", live.map.hidden.size()},
                    {"weeds_never_seen", live.never_seen},
                    {"weeds_not_visited", weeds_not_visited(live)},
                    {"field_seen_fraction", live.seen_fraction},
                    {"explored_m", live.explored_m},
                    {"exploration_legs", live.exploration_legs},
                    {"weeds_reached", m.weeds_reached},
                    {"weeds_missed", m.weeds_missed},
                    {"false_visited", live.false_visited},
                    {"weeds_added", count(mission::LiveEventKind::kAdded)},
                    {"weeds_dropped", count(mission::LiveEventKind::kDropped)},
                    {"plans_improved", count(mission::LiveEventKind::kImproved)},
                    {"insert_latency_ms", {{"median", percentile(add_ms, 0.5)}, {"p99", percentile(add_ms, 0.99)},
                                           {"max", add_ms.empty() ? 0.0 : *std::max_element(add_ms.begin(), add_ms.end())}}},
                    {"first_plan_m", live.first_plan.tour.length_m},
                    {"offline_plan_m", stage.offline_plan_m},
                    {"driven_length_m", m.driven_length_m},
                    {"simulated_time_s", m.sim_time_s},
                    {"finished", m.finished},
                    {"max_final_error_m", m.max_final_error_m ? ordered_json(*m.max_final_error_m) : ordered_json()},
                    {"solve_median_ms", m.solve_median_ms},
                    {"solve_p99_ms", m.solve_p99_ms},
                    {"steps_beside_search", step_times_json(step_times(live, true))},
                    {"steps_without_search", step_times_json(step_times(live, false))},
                    {"solver_failures", m.solver_failures},
                    {"constraint_violations", m.constraint_violations},
                    {"geofence_breaches", m.fence_breaches},
                    {"obstacle_crossings", m.obstacle_crossings},
                    {"samples_outside_fence", m.samples_outside_fence},
                    {"samples_in_obstacles", m.samples_in_obstacles},
                    {"trouble", trouble_json(m.trouble)},
                    {"time", time_json(stage.throughput, false)}};
  out.add("metrics.json", json.dump(2) + "\n");
  out.add("log.csv", io::log_csv(live.result, stage.limits.model));
  mission::Drive drawn;
  drawn.result = live.result;
  out.add("map.svg", report::map_figure(plan.loaded.field, live.first_plan, &drawn,
                                        fmt::format("first plan of the map {:.2f} m and the drive: {}/{} weeds, {} found "
                                                    "on the way, {} false dropped",
                                                    live.first_plan.tour.length_m, m.weeds_reached, m.weeds_total,
                                                    count(mission::LiveEventKind::kAdded),
                                                    count(mission::LiveEventKind::kDropped))));
}

std::string live_summary(const PlanStage& plan, const LiveStage& stage) {
  const mission::LiveDrive& live = stage.live;
  const mission::Metrics& m = stage.metrics;
  const auto false_on_map = std::count(live.map.true_index.begin(), live.map.true_index.end(), -1);
  const std::vector<double> add_ms = latencies_ms(live, mission::LiveEventKind::kAdded);
  const auto count = [&](mission::LiveEventKind kind) {
    return std::count_if(live.log.begin(), live.log.end(), [&](const mission::LiveEvent& e) { return e.kind == kind; });
  };
  std::string t = fmt::format("field           {}: {} weeds\n", plan.field_path, m.weeds_total);
  t += fmt::format("map             {} of them known, {} false; {} to be found\n",
                   static_cast<long>(live.map.weeds.size()) - false_on_map, false_on_map, live.map.hidden.size());
  t += fmt::format("plans           the map's, an open path from the start: {:.2f} m; the whole field's closed tour, "
                   "known from the start: {:.2f} m\n",
                   live.first_plan.tour.length_m, stage.offline_plan_m);
  t += fmt::format("re-planned      {} weeds added (insertion median {:.3f} ms, p99 {:.3f} ms), {} false dropped, {} "
                   "better plans of the rest taken from the background search\n",
                   count(mission::LiveEventKind::kAdded), percentile(add_ms, 0.5), percentile(add_ms, 0.99),
                   count(mission::LiveEventKind::kDropped), count(mission::LiveEventKind::kImproved));
  const int not_visited = weeds_not_visited(live);
  t += fmt::format("closed loop     {}/{} weeds reached{}, {} never seen{}, {} false visited, driven {:.1f} m in {:.1f} s{}\n",
                   m.weeds_reached, m.weeds_total,
                   m.max_final_error_m ? fmt::format(" (max final error {:.3f} m)", *m.max_final_error_m) : std::string(),
                   live.never_seen, not_visited > 0 ? fmt::format(", {} known but not visited", not_visited) : "",
                   live.false_visited, m.driven_length_m, m.sim_time_s,
                   m.finished ? "" : " (stopped at the time limit)");
  t += stage.exploration
           ? fmt::format("explored        {:.1f} m in {} legs to look at what the camera had not seen; {:.1f} % of "
                         "the field seen\n",
                         live.explored_m, live.exploration_legs, 100.0 * live.seen_fraction)
           : fmt::format("field seen      {:.1f} % by the camera{}\n", 100.0 * live.seen_fraction,
                         live.seen_fraction < 1.0 ? " (--explore drives to look at the rest)" : "");
  t += recovered_line(m.trouble);
  if (!plan.loaded.field.boundary.empty() || !plan.loaded.field.obstacles.empty())
    t += fmt::format("driven path     {} samples across the fence, {} within an obstacle's clearance\n",
                     m.samples_outside_fence, m.samples_in_obstacles);
  t += time_line(stage.throughput, false);
  t += fmt::format("solves          median {:.2f} ms, p99 {:.2f} ms, {} failed\n", m.solve_median_ms, m.solve_p99_ms,
                   m.trouble.solves_failed);
  if (stage.background_search) {
    const StepTimes beside = step_times(live, true), without = step_times(live, false);
    t += fmt::format("control steps   {} beside the background search: median {:.2f} ms, p99 {:.2f} ms; {} "
                     "without it: median {:.2f} ms, p99 {:.2f} ms\n",
                     beside.count, beside.median_ms, beside.p99_ms, without.count, without.median_ms, without.p99_ms);
  }
  t += fmt::format("constraints     {}\n", m.constraint_violations == 0
                                               ? std::string("violations: none")
                                               : fmt::format("violated at {} samples", m.constraint_violations));
  return t;
}

std::string live_shortfall(const LiveStage& stage) {
  return shortfall(stage.metrics, stage.live.never_seen, stage.live.false_visited, true);
}

}  // namespace rumex::cli
