// The build's table of generated modules: every module in generated/ is in
// it under its own name, so that a regenerated model needs no list edited.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "rumex/modules/registry.hpp"
#include "unicycle_nlp.h"

namespace fs = std::filesystem;

TEST_CASE("every module in generated/ is in the registry, under the name its descriptor gives itself",
          "[modules]") {
  std::vector<std::string> in_folder;
  for (const auto& entry : fs::directory_iterator(fs::path(RUMEX_SOURCE_DIR) / "generated")) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with("_nlp.c")) in_folder.push_back(file.substr(0, file.size() - 6));
  }
  std::sort(in_folder.begin(), in_folder.end());
  REQUIRE_FALSE(in_folder.empty());

  std::vector<std::string> registered;
  for (const rumex::modules::Module& m : rumex::modules::all()) {
    INFO(m.name);
    CHECK(std::string(m.nlp->name) == m.name);
    registered.emplace_back(m.name);
  }
  CHECK(registered == in_folder);  // the same, in name order
}

TEST_CASE("modules are found by name, and an unknown name finds none", "[modules]") {
  CHECK(rumex::modules::find("unicycle") == &unicycle_nlp);
  CHECK(rumex::modules::find("no_such_model") == nullptr);
  CHECK(rumex::modules::find("") == nullptr);
  const auto small = rumex::modules::names_where([](const rumex_nlp& nlp) { return nlp.n < 10; });
  CHECK(small == std::vector<std::string>{"hs071"});  // 4 variables; the OCPs have a hundred
}
