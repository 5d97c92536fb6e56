// The build's table of generated modules: every module in generated/ is in
// it under its own name, so that a regenerated model needs no list edited.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "rumex/modules/registry.hpp"
#include "rumex/nmpc/ocp_layout.hpp"
#include "unicycle_nlp.h"

namespace fs = std::filesystem;

namespace {

// One entry of the build's RUMEX_MODULE_VARIANTS: NAME=MODEL:HORIZON:DT.
struct Variant {
  std::string name;
  int horizon = 0;
  double dt_s = 0.0;
};

std::vector<Variant> build_variants() {
  std::vector<Variant> variants;
  std::stringstream list(RUMEX_MODULE_VARIANTS);
  for (std::string entry; std::getline(list, entry, ',');) {
    const std::size_t equals = entry.find('='), first = entry.find(':'), second = entry.rfind(':');
    variants.push_back({entry.substr(0, equals), std::stoi(entry.substr(first + 1, second - first - 1)),
                        std::stod(entry.substr(second + 1))});
  }
  return variants;
}

}  // namespace

TEST_CASE("every module in generated/ is in the registry, under the name its descriptor gives itself",
          "[modules]") {
  std::vector<std::string> in_folder;
  for (const auto& entry : fs::directory_iterator(fs::path(RUMEX_SOURCE_DIR) / "generated")) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with("_nlp.c")) in_folder.push_back(file.substr(0, file.size() - 6));
  }
  REQUIRE_FALSE(in_folder.empty());
  for (const Variant& v : build_variants()) in_folder.push_back(v.name);  // made in the build tree
  std::sort(in_folder.begin(), in_folder.end());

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

TEST_CASE("a variant the build generated (RUMEX_MODULE_VARIANTS) is registered with its own horizon and dt",
          "[modules]") {
  const std::vector<Variant> variants = build_variants();
  if (variants.empty()) WARN("this build has no RUMEX_MODULE_VARIANTS; scripts/run-tests.sh configures one");
  for (const Variant& v : variants) {
    INFO("variant " << v.name);
    const rumex_nlp* nlp = rumex::modules::find(v.name);
    REQUIRE(nlp != nullptr);
    const rumex::nmpc::OcpLayout layout = rumex::nmpc::resolve_layout(*nlp);
    CHECK(layout.horizon == v.horizon);
    CHECK(layout.dt_s == Approx(v.dt_s));
  }
}
