// rumex-gen's command line: what it writes, and how it refuses bad requests.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "catalog.hpp"

namespace {

int run(std::vector<const char*> args) {
  args.insert(args.begin(), "rumex-gen");
  return rumex::gen::run_generator_cli(static_cast<int>(args.size()), args.data(), rumex::models::catalog());
}

std::filesystem::path fresh_folder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "rumex-gen-test-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

}  // namespace

TEST_CASE("rumex-gen MODEL --out DIR writes the model and the ABI header", "[cli][generator]") {
  const auto folder = fresh_folder();
  REQUIRE(run({"hs071", "--out", folder.c_str()}) == 0);
  for (const auto& file : rumex::gen::emit_catalog(rumex::models::catalog())) {
    if (!file.name.starts_with("hs071_") && file.name != "rumex_nlp.h") continue;  // other models
    INFO(file.name);
    std::stringstream text;
    text << std::ifstream(folder / file.name, std::ios::binary).rdbuf();
    CHECK(text.str() == file.text);
  }
  CHECK_FALSE(std::filesystem::exists(folder / "hs071_nlp.c.tmp"));  // written atomically
  std::filesystem::remove_all(folder);
}

TEST_CASE("rumex-gen refuses unknown models and options and writes nothing", "[cli][generator][errors]") {
  const auto folder = fresh_folder();
  CHECK(run({"no_such_model", "--out", folder.c_str()}) == 2);
  CHECK(run({"hs071", "--frobnicate", "--out", folder.c_str()}) == 2);
  CHECK(run({"hs071"}) == 2);                       // no --out
  CHECK(run({"--all", "hs071", "--out", folder.c_str()}) == 2);  // both
  CHECK(run({"hs071", "--out"}) == 2);
  CHECK(std::filesystem::is_empty(folder));
  std::filesystem::remove_all(folder);
}
