#include "rumex/io/field_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "csv_table.hpp"

namespace rumex::io {

std::vector<dtsp::Weed> read_field_csv(const std::filesystem::path& path, std::vector<int>* lines) {
  const detail::CsvTable table(path);
  const int cx = table.column("x", "the columns x and y (metres)");
  const int cy = table.column("y", "the columns x and y (metres)");
  std::vector<dtsp::Weed> weeds;
  std::map<std::pair<double, double>, int> seen;  // position -> line
  for (const auto& row : table.rows()) {
    const double x = table.number(row, cx), y = table.number(row, cy);
    if (std::fabs(x) > dtsp::kMaxCoordinate_m || std::fabs(y) > dtsp::kMaxCoordinate_m)
      throw InputError(fmt::format("{}: ({}, {}) lies beyond {:g} m of the origin: not a field's local frame",
                                   table.where(row), x, y, dtsp::kMaxCoordinate_m));
    const auto [it, inserted] = seen.emplace(std::pair{x, y}, row.line);
    if (!inserted)
      throw InputError(table.where(row) + ": duplicate weed, the same position as line " + std::to_string(it->second));
    weeds.push_back({x, y});
    if (lines) lines->push_back(row.line);
  }
  if (weeds.size() < 2)
    throw InputError(table.file() + ": a field needs at least 2 weeds, found " + std::to_string(weeds.size()));
  return weeds;
}

}  // namespace rumex::io
