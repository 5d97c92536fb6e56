// The generated modules of this build, found by name: the build lists every
// generated/<name>_nlp.c (runtime/CMakeLists.txt), so that a model added to
// models/ and regenerated is known to the command line, the benchmarks and
// an installed program without an edit to any list.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rumex_nlp.h"

namespace rumex::modules {

struct Module {
  // The module's name: its files' (generated/<name>_nlp.c), which is the
  // descriptor's own (rumex_nlp::name), e.g. "unicycle".
  const char* name;
  const rumex_nlp* nlp;  // its descriptor, static: valid for the whole program
};

// Every module of the build, in name order.
std::span<const Module> all();

// The module named `name`, or null.
const rumex_nlp* find(std::string_view name);

// The names of the modules for which `accepts(nlp)` holds, in name order,
// e.g. those a controller can drive.
template <class Accepts>
std::vector<std::string> names_where(Accepts accepts) {
  std::vector<std::string> names;
  for (const Module& m : all())
    if (accepts(*m.nlp)) names.emplace_back(m.name);
  return names;
}

}  // namespace rumex::modules
