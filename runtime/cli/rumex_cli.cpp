#include "rumex_cli.hpp"

#include <CLI/CLI.hpp>

#include "plan_command.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::cli {

int run_rumex(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"rumex: plans and drives a weeding robot through a meadow"};
  app.require_subcommand(1);
  const auto plan = add_plan_command(app, out);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err);
  }
  try {
    return plan();
  } catch (const io::InputError& e) {
    err << "rumex: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "rumex: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rumex::cli
