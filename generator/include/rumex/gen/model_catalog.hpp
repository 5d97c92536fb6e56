// What rumex-gen can generate: a list of named models, each producing its C
// files. The generator only runs the list; models/ fills it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rumex/gen/c_emitter.hpp"

namespace rumex::gen {

struct ModelEntry {
  std::string name;         // what the user types: rumex-gen NAME --out DIR
  std::string description;  // one line for --list
  std::function<std::vector<EmittedFile>()> emit;
};

using ModelCatalog = std::vector<ModelEntry>;

// Every file of every model, plus rumex_nlp.h: exactly what generated/ holds.
std::vector<EmittedFile> emit_catalog(const ModelCatalog& catalog);

// The rumex-gen command line. Returns the process exit code; messages go to
// stdout/stderr. Writes each file atomically (temporary file, then rename).
int run_generator_cli(int argc, const char* const* argv, const ModelCatalog& catalog);

}  // namespace rumex::gen
