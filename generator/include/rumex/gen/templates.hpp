// The C text skeletons of templates/ (embedded at build time) and their filling.
// A hole is written @name@; C braces stay as they are.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rumex::gen {

// The text of one file of templates/, e.g. "module.c.in". Throws
// std::invalid_argument for an unknown name.
std::string_view template_text(std::string_view file_name);

// The template with every hole replaced by its value. Throws
// std::invalid_argument naming the template and hole when a hole has no value
// or a value has no hole, so a template and its caller cannot drift apart.
std::string fill_template(std::string_view file_name, const std::map<std::string, std::string>& values);

namespace detail {
struct EmbeddedTemplate {
  std::string_view name;
  std::string_view text;
};
const std::vector<EmbeddedTemplate>& embedded_templates();
}  // namespace detail

}  // namespace rumex::gen
