// `rumex simulate TOUR --field FIELD --out DIR`: drive a planned tour.
#include <memory>

#include "commands.hpp"
#include "options.hpp"
#include "stages.hpp"

namespace rumex::cli {

Action add_simulate_command(CLI::App& app, std::ostream& out, std::ostream& err) {
  struct Args {
    std::string tour, field;
    PlannerArgs planner;
    DriveArgs drive;
    CommonArgs common;
  };
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("simulate", "Drive a planned tour (tour.csv of `rumex plan`) with the NMPC, closed loop");
  c->add_option("tour", args->tour, "tour.csv written by `rumex plan` (index,x,y,heading)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--field", args->field, "The field the tour was planned for (its obstacles and boundary)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--radius", args->planner.radius_m, "Turning radius the tour was planned with, metres")
      ->check(kRadius)
      ->capture_default_str();
  add_drive_options(*c, args->drive, true);
  c->add_flag("--open", args->planner.open, "The tour is an open path from --start (planned with --open)");
  add_common_options(*c, args->common);
  return [c, args, &out, &err]() {
    if (!c->parsed()) return -1;
    OutputFolder folder(args->common.out_dir);
    folder.check_replaceable();  // before the work, not after it
    Progress progress(err, args->common.quiet);
    if (args->planner.open) args->planner.start = args->drive.start;
    const PlanStage plan = read_tour_stage(args->tour, args->field, args->planner, args->drive.robot_radius_m);
    const DriveStage drive = drive_stage(plan, args->drive, args->planner, progress);
    add_drive_files(plan, drive, args->drive, folder);
    out << summary(plan, &drive);
    out << "wrote\n" << folder.write_all(err);
    return exit_code(shortfall(drive.metrics), err);
  };
}

}  // namespace rumex::cli
