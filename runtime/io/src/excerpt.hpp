// Input text quoted in an error message: at most a few dozen characters on
// one line, so that a megabyte cell or a name with a line break cannot turn
// the one-line message into a screenful.
#pragma once

#include <string>

namespace rumex::io::detail {

// `text` with control characters as '?' and cut to max_chars bytes plus
// "..." when longer (a cut may split a multi-byte UTF-8 character; the
// message stays readable).
inline std::string excerpt(const std::string& text, std::size_t max_chars = 40) {
  std::string out = text.substr(0, max_chars);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  if (text.size() > max_chars) out += "...";
  return out;
}

}  // namespace rumex::io::detail
