#include "rumex_cli.hpp"

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::cli {

int run_rumex(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"rumex: plans and drives a weeding robot through a meadow"};
  app.require_subcommand(1);
  const Action actions[] = {add_plan_command(app, out, err), add_simulate_command(app, out, err),
                            add_run_command(app, out, err)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error of rumex.
    err << "rumex: " << e.what() << " (rumex --help, or rumex COMMAND --help)\n";
    return e.get_exit_code() != 0 ? e.get_exit_code() : 2;
  }
  try {
    for (const Action& action : actions) {
      const int code = action();
      if (code >= 0) return code;
    }
    return 2;
  } catch (const io::InputError& e) {
    err << "rumex: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "rumex: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rumex::cli
