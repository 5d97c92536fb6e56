// Turning tapes into C text through the templates of templates/.
#include "rumex/gen/c_emitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "rumex/gen/tape.hpp"
#include "rumex/gen/templates.hpp"

namespace rumex::gen {
namespace {

std::string operand_text(const Operand& op, const Function& f) {
  switch (op.kind) {
    case Operand::Kind::kSlot: return fmt::format("w[{}]", op.index);
    case Operand::Kind::kInput: return fmt::format("{}[{}]", f.inputs()[op.index].name(), op.element);
    case Operand::Kind::kConstant: {
      const std::string text = c_double_literal(op.value);
      return op.value < 0.0 ? fmt::format("({})", text) : text;
    }
  }
  return {};
}

std::string parameter_list(const Function& f) {
  std::vector<std::string> params;
  for (const auto& in : f.inputs()) params.push_back("const double* " + in.name());
  for (const auto& out : f.outputs()) params.push_back("double* " + out.name);
  params.push_back("double* w");
  return fmt::format("{}", fmt::join(params, ", "));
}

std::string function_doc(const Function& f, std::size_t work_size) {
  std::vector<std::string> ins, outs;
  for (const auto& in : f.inputs()) ins.push_back(fmt::format("{}[{}]", in.name(), in.size()));
  for (const auto& out : f.outputs())
    outs.push_back(fmt::format("{}[{}]{}", out.name, out.values.size(), out.sparsity ? " (sparse)" : ""));
  return fmt::format("in: {}; out: {}; w[{}].", fmt::join(ins, ", "), fmt::join(outs, ", "), work_size);
}

// The longest output: an output the caller does not want (NULL) is written
// into that much scratch after the tape's slots instead, so that its pointer
// is checked once per call, not once per element, and the stores stay where
// the tape put them (each frees its slot at once, which keeps w small).
std::size_t discard_size(const Function& f) {
  std::size_t longest = 0;
  for (const auto& out : f.outputs()) longest = std::max(longest, out.values.size());
  return longest;
}

std::size_t function_work_size(const Function& f, const Tape& tape) { return tape.work_size + discard_size(f); }

std::string function_body(const Function& f, const Tape& tape) {
  std::string body;
  for (std::size_t i = 0; i < f.inputs().size(); ++i)
    if (!tape.input_used[i]) body += fmt::format("  (void){};\n", f.inputs()[i].name());
  if (function_work_size(f, tape) == 0) body += "  (void)w;\n";
  for (const auto& out : f.outputs()) {
    if (out.values.empty()) body += fmt::format("  (void){};\n", out.name);
    else body += fmt::format("  double* const {0}_to = {0} ? {0} : w + {1};\n", out.name, tape.work_size);
  }
  for (const Step& s : tape.steps) {
    if (s.kind == Step::Kind::kStore) {
      const std::string& out = f.outputs()[s.output].name;
      body += fmt::format("  {}_to[{}] = {};\n", out, s.element, operand_text(s.args[0], f));
      continue;
    }
    std::array<std::string, 3> args;
    for (std::size_t a = 0; a < s.arity; ++a) args[a] = operand_text(s.args[a], f);
    body += fmt::format("  w[{}] = {};\n", s.slot,
                        fmt::format(fmt::runtime(op_info(s.op).c_format), args[0], args[1], args[2],
                                    static_cast<int>(s.param)));
  }
  return body;
}

template <class T>
std::string array_text(const std::string& type, const std::string& name, const std::vector<T>& values,
                       auto&& format_one) {
  if (values.empty()) return {};
  std::string text = fmt::format("static const {} {}[{}] = {{", type, name, values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += (i % 8 == 0) ? "\n  " : " ";
    text += format_one(values[i]) + ",";
  }
  return text + "\n};\n";
}

}  // namespace

std::string c_macro_name(std::string name) {
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

std::string c_double_literal(double value) {
  if (std::isnan(value)) return "NAN";
  if (std::isinf(value)) return value > 0 ? "INFINITY" : "-INFINITY";
  std::string text = fmt::format("{:.17g}", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string c_array(const std::string& type, const std::string& name, const std::vector<double>& values) {
  return array_text(type, name, values, [](double v) { return c_double_literal(v); });
}

std::string c_array(const std::string& type, const std::string& name, const std::vector<int>& values) {
  return array_text(type, name, values, [](int v) { return std::to_string(v); });
}

EmittedModule emit_c_module(const CModuleSpec& spec) {
  require_c_identifier(spec.stem, "module name");
  EmittedModule module;
  bool special = false;
  std::string declarations;
  std::vector<std::string> patterns, definitions;
  for (const Function& f : spec.functions) {
    const Tape tape = record_tape(f);
    module.work_size = std::max(module.work_size, function_work_size(f, tape));
    special = special || tape.uses_special_functions;
    declarations += fill_template("function_declaration.h.in", {{"doc", function_doc(f, function_work_size(f, tape))},
                                                                {"name", f.name()},
                                                                {"parameters", parameter_list(f)}});
    definitions.push_back(fill_template("function.c.in", {{"name", f.name()},
                                                          {"parameters", parameter_list(f)},
                                                          {"body", function_body(f, tape)}}));
    for (const auto& out : f.outputs()) {
      if (!out.sparsity) continue;
      // "hs071_nlp_jac_g" with output "jac_g" keeps its name; other outputs get a suffix.
      const std::string name = f.name().ends_with(out.name) ? f.name() : f.name() + "_" + out.name;
      std::string pattern = c_array("int", name + "_row_index", out.sparsity->row_index);
      pattern += c_array("int", name + "_col_index", out.sparsity->col_index);
      if (out.values.empty())
        pattern += fmt::format("#define {0}_row_index ((const int*)0)\n#define {0}_col_index ((const int*)0)\n", name);
      pattern += fill_template("pattern_getters.c.in", {{"name", name}, {"nnz", std::to_string(out.values.size())}});
      patterns.push_back(std::move(pattern));
      declarations += fill_template("pattern_getters.h.in", {{"name", name}});
    }
  }

  // One blank line between sections: helpers, patterns, data, functions, descriptor.
  std::vector<std::string> sections;
  if (special) sections.emplace_back(template_text("special_functions.c"));
  sections.insert(sections.end(), patterns.begin(), patterns.end());
  if (!spec.data.empty()) sections.push_back(spec.data);
  sections.insert(sections.end(), definitions.begin(), definitions.end());
  if (!spec.descriptor.empty()) sections.push_back(spec.descriptor);

  const std::string macro_prefix = c_macro_name(spec.stem);
  const std::string header_name = spec.stem + ".h";
  module.header.name = header_name;
  module.header.text = fill_template("module.h.in", {{"banner", spec.banner},
                                                     {"guard", macro_prefix + "_H"},
                                                     {"macro_prefix", macro_prefix},
                                                     {"work_size", std::to_string(module.work_size)},
                                                     {"declarations", declarations + spec.extra_declarations}});
  module.source.name = spec.stem + ".c";
  module.source.text = fill_template("module.c.in", {{"banner", spec.banner},
                                                     {"header", header_name},
                                                     {"sections", fmt::format("{}", fmt::join(sections, "\n"))}});
  module.lines_of_code = static_cast<std::size_t>(std::count(module.source.text.begin(), module.source.text.end(), '\n'));
  return module;
}

}  // namespace rumex::gen
