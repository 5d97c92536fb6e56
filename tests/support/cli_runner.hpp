// Running `rumex` in-process for tests: a fresh temporary folder, files in
// it, and the exit code with everything written to stdout and stderr.
#pragma once

#include <catch2/catch.hpp>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <map>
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

// Rows of a CSV file with a header, as maps from column name to text.
inline std::vector<std::map<std::string, std::string>> csv_rows(const std::filesystem::path& file) {
  std::istringstream in(read(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::map<std::string, std::string> row;
    for (const auto& name : header) std::getline(cells, row[name], ',');
    rows.push_back(row);
  }
  return rows;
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
