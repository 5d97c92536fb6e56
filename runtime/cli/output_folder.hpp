// A command's output files, collected first and written together at the end,
// so that a command that fails on bad input leaves nothing behind. SVG
// figures are also rendered to PNG when rsvg-convert is on the PATH.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>

namespace rumex::cli {

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void add(const std::string& name, std::string text) { files_[name] = std::move(text); }
  // Creates the folder, writes every file atomically, renders PNGs; returns
  // what was written, one name per line, for the report.
  std::string write_all(std::ostream& warnings) const;

 private:
  std::filesystem::path dir_;
  std::map<std::string, std::string> files_;
};

}  // namespace rumex::cli
