// Looking up embedded templates and filling their @holes@.
#include "rumex/gen/templates.hpp"

#include <set>
#include <stdexcept>

namespace rumex::gen {

std::string_view template_text(std::string_view file_name) {
  for (const auto& t : detail::embedded_templates())
    if (t.name == file_name) return t.text;
  throw std::invalid_argument("no template named " + std::string(file_name));
}

std::string fill_template(std::string_view file_name, const std::map<std::string, std::string>& values) {
  const std::string_view text = template_text(file_name);
  std::string out;
  std::set<std::string> used;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t open = text.find('@', pos);
    if (open == std::string_view::npos) break;
    const std::size_t close = text.find('@', open + 1);
    if (close == std::string_view::npos)
      throw std::invalid_argument(std::string(file_name) + ": unmatched '@'");
    const std::string hole(text.substr(open + 1, close - open - 1));
    auto it = values.find(hole);
    if (it == values.end())
      throw std::invalid_argument(std::string(file_name) + ": no value for hole @" + hole + "@");
    out.append(text.substr(pos, open - pos));
    out.append(it->second);
    used.insert(hole);
    pos = close + 1;
  }
  out.append(text.substr(pos));
  for (const auto& [name, value] : values)
    if (!used.count(name)) throw std::invalid_argument(std::string(file_name) + ": no hole @" + name + "@");
  return out;
}

}  // namespace rumex::gen
