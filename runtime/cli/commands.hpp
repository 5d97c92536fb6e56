// The subcommands of `rumex`. Each registers itself on the app and returns
// the action that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>

namespace rumex::cli {

using Action = std::function<int()>;

// plan FIELD: tour.csv, plan.json, path.csv, plan.geojson, map.svg (+ planners.svg).
Action add_plan_command(CLI::App& app, std::ostream& out, std::ostream& err);
// simulate TOUR --field FIELD: the closed-loop run of a planned tour.
Action add_simulate_command(CLI::App& app, std::ostream& out, std::ostream& err);
// run FIELD: plan and simulate.
Action add_run_command(CLI::App& app, std::ostream& out, std::ostream& err);

}  // namespace rumex::cli
