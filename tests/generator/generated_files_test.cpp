// generated/ must hold exactly what the generator makes from models/ today.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "catalog.hpp"

namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// "line N" of the first difference, with both versions of that line.
std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream a(expected), b(actual);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "only in line endings";
    if (la != lb || more_a != more_b)
      return "line " + std::to_string(line) + ":\n  generator: " + (more_a ? la : "<end of file>") +
             "\n  checked in: " + (more_b ? lb : "<end of file>");
  }
}

}  // namespace

TEST_CASE("generated/ is what the generator produces from models/", "[generated]") {
  const std::filesystem::path folder = std::filesystem::path(RUMEX_SOURCE_DIR) / "generated";
  const auto files = rumex::gen::emit_catalog(rumex::models::catalog());
  std::set<std::string> expected_names;
  for (const auto& file : files) {
    expected_names.insert(file.name);
    const auto path = folder / file.name;
    INFO("generated/" << file.name << " is out of date; run `cmake --build build --target regenerate` and commit");
    REQUIRE(std::filesystem::exists(path));
    const std::string checked_in = read_file(path);
    if (checked_in != file.text) FAIL("generated/" << file.name << " differs at " << first_difference(file.text, checked_in));
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    INFO("generated/" << entry.path().filename().string() << " is not produced by any model: remove it");
    CHECK(expected_names.count(entry.path().filename().string()) == 1);
  }
}
