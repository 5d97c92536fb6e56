// What `rumex run` makes of its drive options before it drives: the choices
// it takes for the user where an option is left out.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "arguments.hpp"

using rumex::cli::drive_settings;

TEST_CASE("under slip the terminal band is half the slip per sample, unless given", "[cli][drive]") {
  const rumex::cli::PlannerArgs planner;
  rumex::cli::DriveArgs drive;
  CHECK(drive_settings(drive, planner).tuning.terminal_tolerance.empty());  // noise-free: the module's 1 mm, 1 mrad
  drive.measurement_noise = 0.02;
  CHECK(drive_settings(drive, planner).tuning.terminal_tolerance.empty());  // the filter averages fixes out
  drive.process_noise = 0.01;
  CHECK(drive_settings(drive, planner).tuning.terminal_tolerance == std::vector{0.005, 0.005});
  drive.process_noise = 0.001;
  CHECK(drive_settings(drive, planner).tuning.terminal_tolerance == std::vector{0.001, 0.001});
  drive.process_noise = 0.01;
  drive.terminal_tolerance = {0.002, 0.003};
  CHECK(drive_settings(drive, planner).tuning.terminal_tolerance == std::vector{0.002, 0.003});
}

TEST_CASE("under slip approaches may end straight, for a slack that grows with the slip", "[cli][drive]") {
  const rumex::cli::PlannerArgs planner;
  rumex::cli::DriveArgs drive;
  CHECK(drive_settings(drive, planner).simulation.follower.straight_finish_slack_m == 0.0);  // the plan as it is
  drive.measurement_noise = 0.02;
  CHECK(drive_settings(drive, planner).simulation.follower.straight_finish_slack_m == 0.0);  // no slip, no misses to save
  drive.process_noise = 0.01;
  CHECK(drive_settings(drive, planner).simulation.follower.straight_finish_slack_m == Approx(1.0));
  drive.process_noise = 0.005;
  CHECK(drive_settings(drive, planner).simulation.follower.straight_finish_slack_m == Approx(0.5));
}

TEST_CASE("under slip the robot passes the fence and obstacles at half speed", "[cli][drive]") {
  const rumex::cli::PlannerArgs planner;
  rumex::cli::DriveArgs drive;
  CHECK(std::isinf(drive_settings(drive, planner).simulation.follower.near_obstacle_speed_mps));  // full speed
  drive.measurement_noise = 0.02;
  CHECK(std::isinf(drive_settings(drive, planner).simulation.follower.near_obstacle_speed_mps));
  drive.process_noise = 0.01;
  CHECK(drive_settings(drive, planner).simulation.follower.near_obstacle_speed_mps == Approx(0.25));
}
