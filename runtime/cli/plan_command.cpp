// `rumex plan FIELD --out DIR`: the tour, its files and its map.
#include <algorithm>
#include <memory>

#include "commands.hpp"
#include "options.hpp"
#include "stages.hpp"

namespace rumex::cli {

Action add_plan_command(CLI::App& app, std::ostream& out, std::ostream& err) {
  struct Args {
    std::string field;
    PlannerArgs planner;
    CommonArgs common;
    double robot_radius_m = 0.3;
  };
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("plan", "Plan the tour through a field of weeds (closed Dubins tour)");
  c->add_option("field", args->field, "Field: CSV of x,y in metres, or GeoJSON in lon/lat (see README)")
      ->required()
      ->check(CLI::ExistingFile);
  add_planner_options(*c, args->planner);
  add_skip_option(*c, args->planner);
  c->add_option("--robot-radius", args->robot_radius_m, "Robot radius for the obstacle check, metres")
      ->check(kRobotRadius)
      ->capture_default_str();
  add_common_options(*c, args->common);
  return [c, args, &out, &err]() {
    if (!c->parsed()) return -1;
    OutputFolder folder(args->common.out_dir);
    folder.check_replaceable();  // before the work, not after it
    Progress progress(err, args->common.quiet);
    PlanStage stage = plan_stage(args->field, args->planner, args->robot_radius_m, progress);
    if (!stage.chosen.skipped.empty())
      err << "rumex: skipped " << stage.chosen.skipped.size() << " of " << stage.chosen.input_weeds.size()
          << " weeds the robot cannot visit: " << skipped_list(stage.chosen) << "\n";
    add_plan_files(stage, args->planner, folder);
    out << summary(stage, nullptr);
    // The PNGs get what is left of the limit (a fifth of a second at least:
    // a figure that takes longer is left out, with a warning).
    folder.set_render_timeout(std::max(0.2, seconds_left(stage.deadline)));
    out << "wrote\n" << folder.write_all(err);
    warn_if_over_limit(stage, args->planner.time_limit_s, err);
    return 0;
  };
}

}  // namespace rumex::cli
