// Reading a field of weeds from CSV: a header line naming the columns x and y
// (metres), then one weed per line. Every problem is reported as
// "FILE:LINE: what is wrong".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::io {

// Bad input: the message names the file, the line or field, and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError for a missing file, a missing or wrong header, a line
// that is not two numbers, NaN or infinite values, a coordinate beyond
// dtsp::kMaxCoordinate_m, duplicate weeds, or a field with fewer than 2
// weeds. A UTF-8 byte-order mark before the header is skipped. lines, if
// given, receives each weed's line number (1-based) for later messages.
std::vector<dtsp::Weed> read_field_csv(const std::filesystem::path& path, std::vector<int>* lines = nullptr);

}  // namespace rumex::io
