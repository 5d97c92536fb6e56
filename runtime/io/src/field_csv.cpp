#include "rumex/io/field_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace rumex::io {
namespace {

std::string trim(std::string s) {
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

std::vector<dtsp::Weed> read_field_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file + ": cannot open the file");
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!trim(line).empty()) {
      header = split(line);
      break;
    }
  }
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int cx = column("x"), cy = column("y");
  if (cx < 0 || cy < 0)
    throw InputError(file + ":" + std::to_string(std::max(line_number, 1)) +
                     ": the first line must be a header naming the columns x and y (metres)");

  std::vector<dtsp::Weed> weeds;
  std::map<std::pair<double, double>, int> seen;  // position -> line
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = file + ":" + std::to_string(line_number);
    if (cells.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " fields, found " +
                       std::to_string(cells.size()));
    double value[2];
    const int columns[2] = {cx, cy};
    for (int k = 0; k < 2; ++k) {
      const std::string& cell = cells[columns[k]];
      const char* name = k == 0 ? "x" : "y";
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value[k]);
      if (error != std::errc() || end != cell.data() + cell.size() || cell.empty())
        throw InputError(where + ": " + name + " = '" + cell + "' is not a number");
      if (!std::isfinite(value[k])) throw InputError(where + ": " + name + " is not finite");
    }
    const auto [it, inserted] = seen.emplace(std::pair{value[0], value[1]}, line_number);
    if (!inserted)
      throw InputError(where + ": duplicate weed, the same position as line " + std::to_string(it->second));
    weeds.push_back({value[0], value[1]});
  }
  if (weeds.size() < 2)
    throw InputError(file + ": a field needs at least 2 weeds, found " + std::to_string(weeds.size()));
  return weeds;
}

}  // namespace rumex::io
