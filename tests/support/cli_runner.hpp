// Running `rumex` in-process for tests: a fresh temporary folder, files in
// it, and the exit code with everything written to stdout and stderr.
#pragma once

#include <catch2/catch.hpp>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rumex_cli.hpp"

namespace rumex::test {

inline std::filesystem::path fresh_folder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "rumex-cli-test-XXXXXX").string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

inline std::filesystem::path write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

inline std::string read(const std::filesystem::path& file) {
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

struct CommandRun {
  int code;
  std::string out, err;
};

inline CommandRun run_rumex_command(std::vector<std::string> args) {
  args.insert(args.begin(), "rumex");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = rumex::cli::run_rumex(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

}  // namespace rumex::test
