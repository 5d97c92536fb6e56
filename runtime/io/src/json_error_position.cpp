#include "json_error_position.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace rumex::io::detail {
namespace {

using nlohmann::json;

// Accepts every event and remembers the byte of the first error.
struct ErrorByte : nlohmann::json_sax<json> {
  std::size_t byte = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception&) override {
    byte = position;
    return false;
  }
};

}  // namespace

int json_error_line(const std::string& text) {
  ErrorByte sax;
  json::sax_parse(text, &sax);
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(sax.byte, text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

}  // namespace rumex::io::detail
