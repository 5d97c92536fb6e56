// Comma-separated option values of the benchmark programs: "4,8,10" -> {4, 8, 10}.
#pragma once

#include <sstream>
#include <type_traits>
#include <string>
#include <vector>

namespace rumex::bench {

inline std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) v.push_back(item);
  return v;
}

template <class Number>
std::vector<Number> parse_numbers(const std::string& s) {
  std::vector<Number> v;
  for (const std::string& item : split_words(s)) {
    if constexpr (std::is_integral_v<Number>) v.push_back(static_cast<Number>(std::stoi(item)));
    else v.push_back(static_cast<Number>(std::stod(item)));
  }
  return v;
}

}  // namespace rumex::bench
