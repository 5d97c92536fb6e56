// What rumex-gen can generate: a list of named models, each producing its C
// files. The generator only runs the list; models/ fills it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rumex/gen/c_emitter.hpp"

namespace rumex::gen {

// Generation-time settings from rumex-gen's command line; unset ones keep
// the model's own. The generator only checks their form: what a horizon or a
// sampling time means is the model's business.
struct GenerationSettings {
  std::optional<int> horizon;       // --horizon N: intervals of the prediction
  std::optional<double> dt_s;       // --dt DT: seconds per interval
  std::optional<std::string> name;  // --name NAME: the module's C name (NAME_nlp)
};

struct ModelEntry {
  std::string name;         // what the user types: rumex-gen NAME --out DIR
  std::string description;  // one line for --list
  std::function<std::vector<EmittedFile>(const GenerationSettings&)> emit;
  // Whether the model takes --horizon, --dt and --name (an optimal-control
  // problem); the others refuse them.
  bool takes_settings = false;
};

using ModelCatalog = std::vector<ModelEntry>;

// Every file of every model, plus rumex_nlp.h: exactly what generated/ holds.
std::vector<EmittedFile> emit_catalog(const ModelCatalog& catalog);

// The rumex-gen command line. Returns the process exit code; messages go to
// stdout/stderr. Writes each file atomically (temporary file, then rename).
int run_generator_cli(int argc, const char* const* argv, const ModelCatalog& catalog);

}  // namespace rumex::gen
