// `rumex run FIELD --out DIR`: plan, drive, and every file of both.
#include <algorithm>
#include <array>
#include <memory>

#include "commands.hpp"
#include "live_stage.hpp"
#include "options.hpp"
#include "stages.hpp"

namespace rumex::cli {

Action add_run_command(CLI::App& app, std::ostream& out, std::ostream& err) {
  struct Args {
    std::string field;
    PlannerArgs planner;
    DriveArgs drive;
    DiscoveryArgs discovery;
    CommonArgs common;
  };
  // The camera of a field known in part: meaningless without one.
  static constexpr std::array kCameraOptions{"--sensor-range", "--field-of-view", "--discovery-seed"};
  auto args = std::make_shared<Args>();
  args->planner.method = "both";
  CLI::App* c = app.add_subcommand("run", "Plan the tour through a field and drive it with the NMPC, closed loop");
  c->add_option("field", args->field, "Field: CSV of x,y in metres, or GeoJSON in lon/lat (see README)")
      ->required()
      ->check(CLI::ExistingFile);
  add_planner_options(*c, args->planner);
  add_skip_option(*c, args->planner);
  add_drive_options(*c, args->drive, false);
  add_discovery_options(*c, args->discovery);
  add_common_options(*c, args->common);
  return [c, args, &out, &err]() {
    if (!c->parsed()) return -1;
    if (args->planner.method == "euclidean")
      throw std::invalid_argument("--method euclidean plans only; run drives coupled, decoupled or exact tours");
    // Settings and folder problems (radius below r_min) before any planning.
    (void)drive_settings(args->drive, args->planner);
    OutputFolder folder(args->common.out_dir);
    folder.check_replaceable();
    Progress progress(err, args->common.quiet);
    if (args->discovery.improve_every != 1 && args->discovery.improve_rounds == 0)
      throw std::invalid_argument("--improve-every: only with --improve-rounds above 0");
    if (args->discovery.enabled()) {
      // A field known in part is planned and re-planned by the coupled
      // search and ends on its last weed; the whole field's coupled plan is
      // the yardstick.
      if (args->planner.method != "both" && args->planner.method != "coupled")
        throw std::invalid_argument("--method " + args->planner.method +
                                    ": a field known in part (--known-fraction, --false-detections) is planned coupled");
      if (args->drive.closed)
        throw std::invalid_argument("--closed: a field known in part (--known-fraction, --false-detections) ends on its "
                                    "last weed");
      args->planner.method = "coupled";
    } else if (const auto camera = std::find_if(
                   kCameraOptions.begin(), kCameraOptions.end(), [&](const char* name) { return c->count(name) > 0; });
               camera != kCameraOptions.end()) {
      throw std::invalid_argument(std::string(*camera) +
                                  ": only with a field known in part (--known-fraction, --false-detections)");
    } else if (args->discovery.improve_rounds > 0) {
      throw std::invalid_argument("--improve-rounds: only with a field known in part (--known-fraction, --false-detections)");
    } else if (args->discovery.explore || args->discovery.explore_budget_m) {
      throw std::invalid_argument("--explore: only with a field known in part (--known-fraction, --false-detections)");
    }
    PlanStage plan = plan_stage(args->field, args->planner, args->drive.robot_radius_m, progress);
    if (!plan.chosen.skipped.empty())
      err << "rumex: skipped " << plan.chosen.skipped.size() << " of " << plan.chosen.input_weeds.size()
          << " weeds the robot cannot visit: " << skipped_list(plan.chosen) << "\n";
    if (args->discovery.enabled()) {
      // The whole field's coupled plan above is the yardstick; the robot
      // drives the map's, re-planned on the way.
      const LiveStage live = live_stage(plan, args->discovery, args->drive, args->planner, progress);
      add_live_files(plan, live, folder);
      out << live_summary(plan, live);
      out << "wrote\n" << folder.write_all(err);
      return exit_code(live_shortfall(live), err);
    }
    const DriveStage drive = drive_stage(plan, args->drive, args->planner, progress);
    add_plan_files(plan, args->planner, folder);
    add_drive_files(plan, drive, args->drive, folder);
    out << summary(plan, &drive);
    out << "wrote\n" << folder.write_all(err);
    return exit_code(shortfall(drive.metrics), err);
  };
}

}  // namespace rumex::cli
