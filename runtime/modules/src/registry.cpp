// Lookup in the build's table of modules (module_table.cpp, made by CMake).
#include "rumex/modules/registry.hpp"

#include <algorithm>

namespace rumex::modules {

const rumex_nlp* find(std::string_view name) {
  const auto modules = all();
  const auto it = std::find_if(modules.begin(), modules.end(), [&](const Module& m) { return name == m.name; });
  return it == modules.end() ? nullptr : it->nlp;
}

}  // namespace rumex::modules
