// A small CSV reader shared by the field and tour readers: a header line, then
// rows of comma-separated cells, every problem reported as "FILE:LINE: ...".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rumex::io::detail {

struct CsvRow {
  int line = 0;
  std::vector<std::string> cells;
};

class CsvTable {
 public:
  // Reads the whole file; blank lines are skipped. Throws InputError for a
  // missing file or a row whose cell count differs from the header's.
  explicit CsvTable(const std::filesystem::path& path);

  const std::string& file() const { return file_; }
  const std::vector<CsvRow>& rows() const { return rows_; }

  // The header's column called `name`; throws InputError (naming the header
  // line and `what_for`) if there is none.
  int column(const std::string& name, const std::string& what_for) const;

  // The finite number in `row` at `column`; throws InputError naming the
  // line, the column and the bad text.
  double number(const CsvRow& row, int column) const;

  std::string where(const CsvRow& row) const { return file_ + ":" + std::to_string(row.line); }

 private:
  std::string file_;
  int header_line_ = 1;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

}  // namespace rumex::io::detail
