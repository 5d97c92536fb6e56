#include "csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "excerpt.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::io::detail {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  const auto last = s.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable::CsvTable(const std::filesystem::path& path) : file_(path.string()) {
  std::ifstream in(path);
  if (!in) throw InputError(file_ + ": cannot open the file");
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    if (!have_header) {
      // Spreadsheets on Windows start UTF-8 files with a byte-order mark.
      if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
      header_ = split(line);
      header_line_ = line_number;
      have_header = true;
      continue;
    }
    CsvRow row{line_number, split(line)};
    if (row.cells.size() != header_.size())
      throw InputError(where(row) + ": expected " + std::to_string(header_.size()) + " fields, found " +
                       std::to_string(row.cells.size()));
    rows_.push_back(std::move(row));
  }
}

int CsvTable::column(const std::string& name, const std::string& what_for) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end())
    throw InputError(file_ + ":" + std::to_string(header_line_) + ": the first line must be a header naming " +
                     what_for);
  return static_cast<int>(it - header_.begin());
}

double CsvTable::number(const CsvRow& row, int column) const {
  const std::string& cell = row.cells[column];
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size() || cell.empty())
    throw InputError(where(row) + ": " + excerpt(header_[column]) + " = '" + excerpt(cell) + "' is not a number");
  if (!std::isfinite(value)) throw InputError(where(row) + ": " + excerpt(header_[column]) + " is not finite");
  return value;
}

}  // namespace rumex::io::detail
