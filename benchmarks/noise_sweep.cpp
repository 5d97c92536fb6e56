// Noise sweep: `rumex run`'s closed loop, exactly as the command sets it up
// (Kalman filter tuned to the noise), under wheel slip and localisation
// noise, several seeds each, against the same field driven without noise.
//
//   noise_sweep [--fields data/small_field.csv,data/meadow.geojson] [--seeds 5]
//               [--generated WEEDS:OBSTACLES:SEED,...] [--noise PROCESS:MEASUREMENT,...]
//               [--threads 2] [--json FILE] [--logs DIR]
//
// --logs writes each field's noise-free run into DIR as FIELD_log.csv and
// FIELD_drive_path.csv (the driven segments), and each noisy run as
// FIELD_noiseN_seedS_log.csv (FIELD and N count from 0), to look into a run.
//
// --generated adds seeded synthetic fields (issue 13): WEEDS uniform at the
// paper's density inside a fence with a notch, OBSTACLES circles, convex
// polygons and stars among them (benchmarks/obstacle_shapes.hpp); weeds the
// robot cannot stand on with the plans' margin are left out.
//
// Per field and noise: weeds treated within 5 cm of their true position
// (worst seed), weeds missed, the largest true final error, failed solves,
// limit violations, samples outside the fence or in an obstacle's clearance,
// and the driving time over the noise-free run's (worst seed).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "list_arguments.hpp"
#include "obstacle_fields.hpp"
#include "rumex/dtsp/synthetic_fields.hpp"
#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex/mission/reachability.hpp"
#include "rumex/io/outputs.hpp"
#include "stages.hpp"

using namespace rumex;

namespace {

void write_log(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("noise_sweep: cannot write " + path);
}

struct Noise {
  double process = 0.0, measurement = 0.0;
};

struct Row {
  std::string field;
  Noise noise;
  int seeds = 0;
  int weeds_total = 0;
  int worst_reached = 1 << 30;
  int missed = 0;
  double max_error_m = 0.0;
  int failed_solves = 0, violations = 0, outside = 0, retries = 0;
  double worst_time_ratio = 0.0;
  bool all_finished = true;
};

struct Generated {
  int weeds = 0, obstacles = 0;
  std::uint64_t seed = 1;
};

// A generated field planned as `rumex plan` plans a file's (the coupled method).
cli::PlanStage generated_stage(const Generated& g, const cli::PlannerArgs& planner, double robot_radius_m) {
  const std::vector<dtsp::Weed> all = dtsp::uniform_field_at_paper_density(g.weeds, g.seed);
  const freespace::FieldShapes shapes = bench::obstacles_among(all, g.obstacles, g.seed + 1000, robot_radius_m);
  mission::Field field;
  for (const auto& c : shapes.boundary->corners) field.boundary.push_back({c.x_m, c.y_m});
  for (std::size_t k = 0; k < shapes.circles.size(); ++k)
    field.obstacles.push_back({fmt::format("circle {}", k), {shapes.circles[k].centre.x_m, shapes.circles[k].centre.y_m},
                               shapes.circles[k].radius_m, {}});
  for (std::size_t k = 0; k < shapes.polygons.size(); ++k) {
    std::vector<mission::Point> outline;
    for (const auto& c : shapes.polygons[k].corners) outline.push_back({c.x_m, c.y_m});
    field.obstacles.push_back(mission::obstacle_around(fmt::format("polygon {}", k), outline));
  }
  // The weeds `rumex run --skip-unreachable` would plan: the robot fits on
  // them with the plans' margin, and some forward path goes there and back.
  const freespace::FreeSpace standing = mission::planning_space(field, robot_radius_m);
  for (const dtsp::Weed& w : all)
    if (standing.clearance_m(freespace::Point{w.x_m, w.y_m}) >= 0.0) field.weeds.push_back(w);
  const std::size_t room = field.weeds.size();
  std::vector<dtsp::Weed> reachable;
  const auto unreachable = mission::unreachable_weeds(field, planner.radius_m, robot_radius_m, planner.headings,
                                                      dtsp::FreeSpaceLengths::planning_limits());
  for (std::size_t i = 0, u = 0; i < field.weeds.size(); ++i) {
    if (u < unreachable.size() && unreachable[u].weed == static_cast<int>(i)) ++u;
    else reachable.push_back(field.weeds[i]);
  }
  field.weeds = std::move(reachable);
  cli::PlanStage stage;
  stage.field_path = fmt::format("generated {}:{}:{} ({} weeds: {} without room, {} unreachable; {} obstacles)",
                                 g.weeds, g.obstacles, g.seed, field.weeds.size(), all.size() - room,
                                 unreachable.size(), field.obstacles.size());
  stage.reference = mission::reference_lengths(field);
  mission::PlanSettings settings = cli::plan_settings(planner);
  settings.planner.euclidean_order = stage.reference.euclidean_order;
  stage.tours.push_back(mission::plan_field(field, mission::Method::kCoupled, settings, robot_radius_m));
  stage.loaded.field = std::move(field);
  return stage;
}

struct Job {
  std::size_t field;
  std::size_t noise;
  std::uint64_t seed;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> fields{"data/small_field.csv", "data/meadow.geojson"};
  std::vector<Noise> noises{{0.005, 0.0}, {0.01, 0.0}, {0.0, 0.01}, {0.0, 0.02}, {0.005, 0.01}, {0.01, 0.02}};
  std::vector<Generated> generated;
  int seeds = 5, threads = 2;
  std::string json_path, logs_dir;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 == argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++i];
      };
      if (arg == "--fields") fields = bench::split_words(value());
      else if (arg == "--seeds") seeds = std::stoi(value());
      else if (arg == "--threads") threads = std::stoi(value());
      else if (arg == "--json") json_path = value();
      else if (arg == "--logs") logs_dir = value();
      else if (arg == "--generated") {
        for (const std::string& spec : bench::split_words(value())) {
          const auto numbers = bench::parse_numbers<double>(std::string(spec).replace(spec.find(':'), 1, ",").replace(
              spec.rfind(':'), 1, ","));
          if (numbers.size() != 3) throw std::invalid_argument("--generated takes WEEDS:OBSTACLES:SEED,...");
          generated.push_back({static_cast<int>(numbers[0]), static_cast<int>(numbers[1]),
                               static_cast<std::uint64_t>(numbers[2])});
        }
      }
      else if (arg == "--noise") {
        noises.clear();
        for (const std::string& pair : bench::split_words(value())) {
          const auto colon = pair.find(':');
          if (colon == std::string::npos) throw std::invalid_argument("--noise takes PROCESS:MEASUREMENT,...");
          noises.push_back({std::stod(pair.substr(0, colon)), std::stod(pair.substr(colon + 1))});
        }
      } else throw std::invalid_argument("unknown option " + arg);
    }
    if (seeds < 1 || threads < 1 || threads > 2) throw std::invalid_argument("--seeds >= 1, --threads 1 or 2");
    // Made here, so that a folder that cannot be is an error now, not a run
    // of lost logs.
    if (!logs_dir.empty()) std::filesystem::create_directories(logs_dir);
  } catch (const std::exception& e) {
    std::cerr << "noise_sweep: " << e.what() << "\n";
    return 2;
  }

  cli::PlannerArgs planner;
  planner.method = "coupled";
  cli::Progress quiet(std::cerr, true);
  std::vector<cli::PlanStage> plans;
  std::vector<double> quiet_time_s;
  for (const std::string& f : fields) plans.push_back(cli::plan_stage(f, planner, 0.3, quiet));
  for (const Generated& g : generated) {
    plans.push_back(generated_stage(g, planner, 0.3));
    fields.push_back(plans.back().field_path);
  }
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string& f = fields[k];
    const mission::PlannedTour& plan = plans[k].tours.front();
    std::cerr << fmt::format("{}: the plan leaves the fence in {} and comes within an obstacle's clearance in {} "
                             "stretch(es)\n", f, plan.outside_fence.size(), plan.through_obstacles.size());
    const cli::DriveStage calm = cli::drive_stage(plans[k], cli::DriveArgs{}, planner, quiet);
    quiet_time_s.push_back(calm.metrics.sim_time_s);
    if (!logs_dir.empty()) {
      write_log(logs_dir + "/" + std::to_string(k) + "_log.csv", io::log_csv(calm.drive.result, calm.limits.model));
      write_log(logs_dir + "/" + std::to_string(k) + "_drive_path.csv", io::path_csv(calm.drive.segments));
    }
    std::cerr << fmt::format("{}: noise-free {}/{} weeds in {:.1f} s, max error {:.3f} m, {} failed solves, {} "
                             "violations, {} samples outside the fence or in an obstacle's clearance\n",
                             f, calm.metrics.weeds_reached, calm.metrics.weeds_total, calm.metrics.sim_time_s,
                             calm.metrics.max_final_error_m.value_or(0.0), calm.metrics.trouble.solves_failed,
                             calm.metrics.constraint_violations,
                             calm.metrics.samples_outside_fence + calm.metrics.samples_in_obstacles);
  }

  std::vector<Row> rows;
  std::vector<Job> jobs;
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (std::size_t n = 0; n < noises.size(); ++n) {
      rows.push_back({fields[f], noises[n]});
      for (int s = 1; s <= seeds; ++s) jobs.push_back({f, n, static_cast<std::uint64_t>(s)});
    }
  std::mutex lock;
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      const Job& job = jobs[j];
      cli::DriveArgs drive;
      drive.process_noise = noises[job.noise].process;
      drive.measurement_noise = noises[job.noise].measurement;
      drive.noise_seed = job.seed;
      const cli::DriveStage run = cli::drive_stage(plans[job.field], drive, planner, quiet);
      const mission::Metrics& m = run.metrics;
      if (!logs_dir.empty())
        write_log(fmt::format("{}/{}_noise{}_seed{}_log.csv", logs_dir, job.field, job.noise, job.seed),
                  io::log_csv(run.drive.result, run.limits.model));
      std::lock_guard guard(lock);
      Row& row = rows[job.field * noises.size() + job.noise];
      ++row.seeds;
      row.weeds_total = m.weeds_total;
      row.worst_reached = std::min(row.worst_reached, m.weeds_reached);
      row.missed += m.weeds_missed;
      row.max_error_m = std::max(row.max_error_m, m.max_final_error_m.value_or(0.0));
      row.failed_solves += m.trouble.solves_failed;
      row.violations += m.constraint_violations;
      row.outside += m.samples_outside_fence + m.samples_in_obstacles;
      row.retries += m.trouble.retries;
      row.worst_time_ratio = std::max(row.worst_time_ratio, m.sim_time_s / quiet_time_s[job.field]);
      row.all_finished = row.all_finished && m.finished;
      std::cerr << fmt::format("{} process {} measurement {} seed {}: {}/{} weeds, {} missed, max error {:.3f} m, "
                               "{} failed solves, time x{:.2f}\n",
                               fields[job.field], drive.process_noise, drive.measurement_noise, job.seed,
                               m.weeds_reached, m.weeds_total, m.weeds_missed, m.max_final_error_m.value_or(0.0),
                               m.trouble.solves_failed, m.sim_time_s / quiet_time_s[job.field]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();

  std::string table = fmt::format(
      "| field | process | measurement | seeds | weeds within 5 cm (worst seed) | missed (all seeds) | max true error m | "
      "failed solves | violations | samples outside/in obstacles | retries | time / noise-free (worst) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::string json = "[";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    table += fmt::format("| {} | {} | {} | {} | {}/{} | {} | {:.3f} | {} | {} | {} | {} | {:.2f}{} |\n", r.field,
                         r.noise.process, r.noise.measurement, r.seeds, r.worst_reached, r.weeds_total, r.missed,
                         r.max_error_m, r.failed_solves, r.violations, r.outside, r.retries, r.worst_time_ratio,
                         r.all_finished ? "" : " (time limit)");
    json += fmt::format(
        "{}{{\"field\": \"{}\", \"process\": {}, \"measurement\": {}, \"seeds\": {}, \"worst_reached\": {}, "
        "\"weeds_total\": {}, \"missed\": {}, \"max_error_m\": {:.4f}, \"failed_solves\": {}, \"violations\": {}, "
        "\"outside\": {}, \"retries\": {}, \"worst_time_ratio\": {:.3f}, \"all_finished\": {}}}",
        k ? ",\n " : "", r.field, r.noise.process, r.noise.measurement, r.seeds, r.worst_reached, r.weeds_total,
        r.missed, r.max_error_m, r.failed_solves, r.violations, r.outside, r.retries, r.worst_time_ratio,
        r.all_finished ? "true" : "false");
  }
  json += "]\n";
  std::cout << table;
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
}
