// rumex-gen's command line: what it writes, and how it refuses bad requests.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "catalog.hpp"
#include "rumex/gen/c_loader.hpp"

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

TEST_CASE("rumex-gen unicycle --horizon 10 --dt 0.05 --name unicycle_n10: a module of that horizon, which compiles",
          "[cli][generator]") {
  const auto folder = fresh_folder();
  REQUIRE(run({"unicycle", "--horizon", "10", "--dt", "0.05", "--name", "unicycle_n10", "--out", folder.c_str()}) == 0);
  std::vector<rumex::gen::EmittedFile> files;
  for (const char* name : {"rumex_nlp.h", "unicycle_n10_nlp.h", "unicycle_n10_nlp.c"}) {
    INFO(name);
    REQUIRE(std::filesystem::exists(folder / name));
    std::stringstream text;
    text << std::ifstream(folder / name, std::ios::binary).rdbuf();
    files.push_back({name, text.str()});
  }
  const std::string& header = files[1].text;
  CHECK(header.find("#define UNICYCLE_N10_NLP_HORIZON 10\n") != std::string::npos);
  CHECK(header.find("#define UNICYCLE_N10_NLP_DT_S 0.05") != std::string::npos);
  // 10 stages of [u(k), x(k+1)] = 5 values, s, the 3 terminal slacks.
  CHECK(header.find("in: x[54]") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(folder / "unicycle_nlp.h"));  // the catalog's module is not touched
  const rumex::gen::LoadedCModule loaded(files);  // throws on any compiler diagnostic
  CHECK(loaded.symbol("unicycle_n10_nlp") != nullptr);
  std::filesystem::remove_all(folder);
}

TEST_CASE("rumex-gen refuses generation settings that are malformed or do not apply, and writes nothing",
          "[cli][generator][errors]") {
  const auto folder = fresh_folder();
  CHECK(run({"unicycle", "--horizon", "0", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--horizon", "12.5", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--horizon", "100000", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--dt", "nan", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--dt", "-0.1", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--name", "9lives", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--name", "a-b", "--out", folder.c_str()}) == 2);
  CHECK(run({"unicycle", "--out", folder.c_str(), "--horizon"}) == 2);  // no value
  CHECK(run({"hs071", "--horizon", "5", "--out", folder.c_str()}) == 2);  // no horizon to set
  CHECK(run({"--all", "--dt", "0.2", "--out", folder.c_str()}) == 2);
  CHECK(std::filesystem::is_empty(folder));
  std::filesystem::remove_all(folder);
}
