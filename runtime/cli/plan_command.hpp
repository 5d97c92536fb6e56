// `rumex plan`: field CSV in, tour.csv and plan.json out.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>

namespace rumex::cli {

// Registers the subcommand on `app`; the returned action runs it after parsing.
std::function<int()> add_plan_command(CLI::App& app, std::ostream& out);

}  // namespace rumex::cli
