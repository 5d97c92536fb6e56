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
// that is not two numbers, NaN or infinite values, duplicate weeds, or a
// field with fewer than 2 weeds.
std::vector<dtsp::Weed> read_field_csv(const std::filesystem::path& path);

}  // namespace rumex::io
