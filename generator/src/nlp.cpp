// NLP problems: validation, derivative functions and the module with its descriptor.
#include "rumex/gen/nlp.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <stdexcept>

#include "rumex/gen/derivatives.hpp"
#include "rumex/gen/templates.hpp"

namespace rumex::gen {
namespace {

void check_bounds(double lower, double upper, const std::string& what) {
  if (std::isnan(lower) || std::isnan(upper) || lower > upper || lower == kInfinity || upper == -kInfinity)
    throw std::invalid_argument(fmt::format("{}: bounds [{}, {}] are not an interval", what, lower, upper));
}

std::uint64_t combine(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdULL;
}

std::uint64_t combine(std::uint64_t h, const std::vector<double>& values) {
  for (double v : values) h = combine(h, std::bit_cast<std::uint64_t>(v));
  return combine(h, values.size());
}

// Names and kinds end up in C string literals and CSV headers: printable
// ASCII without quotes, backslashes or commas.
void require_label(const std::string& text, const std::string& what) {
  for (unsigned char c : text)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\' || c == ',')
      throw std::invalid_argument(
          fmt::format("{}: \"{}\" is not printable ASCII without quotes, backslashes and commas", what, text));
}

// A description ends up in a C string literal and in a C comment.
void require_description(const std::string& text, const std::string& what) {
  for (unsigned char c : text)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\')
      throw std::invalid_argument(fmt::format("{}: \"{}\" is not printable ASCII without quotes and backslashes", what, text));
  if (text.find("*/") != std::string::npos) throw std::invalid_argument(what + ": a description may not hold \"*/\"");
}

std::uint64_t combine(std::uint64_t h, const std::vector<std::string>& texts) {
  for (const std::string& t : texts) {
    for (unsigned char c : t) h = combine(h, c);
    h = combine(h, t.size());
  }
  return combine(h, texts.size());
}

// A pointer field of the descriptor: the array's name, or NULL when it is empty.
std::string array_ref(const std::string& name, std::size_t size) { return size == 0 ? "NULL" : name; }

}  // namespace

NlpProblem::NlpProblem(std::string name, std::size_t n, std::size_t np)
    : name_(std::move(name)),
      x_("x", n),
      p_("p", np),
      x_lower_(n, -kInfinity),
      x_upper_(n, kInfinity),
      x_init_(n, 0.0),
      p_default_(np, 0.0) {
  require_c_identifier(name_, "model name");
}

void NlpProblem::set_variable(std::size_t i, double lower, double upper, double initial) {
  const std::string what = fmt::format("model {}: variable x[{}]", name_, i);
  if (i >= x_.size()) throw std::out_of_range(what + " does not exist");
  check_bounds(lower, upper, what);
  if (!std::isfinite(initial)) throw std::invalid_argument(what + ": initial value is not finite");
  x_lower_[i] = lower;
  x_upper_[i] = upper;
  x_init_[i] = initial;
}

std::size_t NlpProblem::add_constraint(Expr g, double lower, double upper, std::string kind) {
  const std::string what = fmt::format("model {}: constraint g[{}]", name_, constraints_.size());
  check_bounds(lower, upper, what);
  require_label(kind, what + " kind");
  constraints_.push_back(g);
  g_lower_.push_back(lower);
  g_upper_.push_back(upper);
  g_kinds_.push_back(std::move(kind));
  return constraints_.size() - 1;
}

void NlpProblem::set_parameter_default(std::size_t i, double value) {
  if (i >= p_.size()) throw std::out_of_range(fmt::format("model {}: parameter p[{}] does not exist", name_, i));
  if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("model {}: p[{}] default is not finite", name_, i));
  p_default_[i] = value;
}

namespace {

void add_block(std::vector<NlpProblem::Block>& blocks, const std::string& model, const char* vector,
               std::size_t vector_size, const std::string& name, std::size_t offset, std::size_t size,
               std::string description) {
  require_c_identifier(name, "block name");
  const std::string what = fmt::format("model {}: block {}.{}", model, vector, name);
  require_description(description, what + " description");
  if (size == 0 || offset + size > vector_size)
    throw std::invalid_argument(fmt::format("{} [{}, {}) does not fit in {} of size {}", what, offset, offset + size,
                                            vector, vector_size));
  for (const auto& b : blocks) {
    if (c_macro_name(b.name) == c_macro_name(name)) throw std::invalid_argument(what + " is named twice (ignoring case)");
    if (offset < b.offset + b.size && b.offset < offset + size)
      throw std::invalid_argument(what + " overlaps block " + b.name);
  }
  blocks.push_back({name, offset, size, std::move(description)});
}

// `static const rumex_nlp_block NAME[] = {...};`, or nothing when there are none.
std::string block_table(const std::string& name, const std::vector<NlpProblem::Block>& blocks) {
  if (blocks.empty()) return {};
  std::string text = fmt::format("static const rumex_nlp_block {}[{}] = {{\n", name, blocks.size());
  for (const auto& b : blocks)
    text += fmt::format("  {{.name = \"{}\", .offset = {}, .size = {}, .description = {}}},\n", b.name, b.offset,
                        b.size, b.description.empty() ? "NULL" : "\"" + b.description + "\"");
  return text + "};\n";
}

std::string constant_table(const std::string& name, const std::vector<std::pair<std::string, double>>& constants) {
  if (constants.empty()) return {};
  std::string text = fmt::format("static const rumex_nlp_constant {}[{}] = {{\n", name, constants.size());
  for (const auto& [key, value] : constants)
    text += fmt::format("  {{.name = \"{}\", .value = {}}},\n", key, c_double_literal(value));
  return text + "};\n";
}

// `static const char* const NAME[] = {...};`, or nothing when every text is
// empty (the descriptor then has NULL).
std::string string_table(const std::string& name, const std::vector<std::string>& texts) {
  bool any = false;
  for (const std::string& t : texts) any = any || !t.empty();
  if (!any) return {};
  std::string text = fmt::format("static const char* const {}[{}] = {{\n", name, texts.size());
  for (const std::string& t : texts) text += fmt::format("  \"{}\",\n", t);
  return text + "};\n";
}

bool any_text(const std::vector<std::string>& texts) {
  for (const std::string& t : texts)
    if (!t.empty()) return true;
  return false;
}

std::string block_macros(const std::string& prefix, const char* vector, const std::vector<NlpProblem::Block>& blocks) {
  std::string text;
  for (const auto& b : blocks) {
    const std::string macro = c_macro_name(fmt::format("{}_{}_{}", prefix, vector, b.name));
    if (!b.description.empty()) text += fmt::format("/* {}.{}: {} */\n", vector, b.name, b.description);
    text += fmt::format("#define {} {}\n#define {}_SIZE {}\n", macro, b.offset, macro, b.size);
  }
  return text;
}

}  // namespace

void NlpProblem::name_variables(const std::string& name, std::size_t offset, std::size_t size,
                                std::string description) {
  add_block(variable_blocks_, name_, "x", x_.size(), name, offset, size, std::move(description));
}

void NlpProblem::name_parameters(const std::string& name, std::size_t offset, std::size_t size,
                                 std::string description) {
  add_block(parameter_blocks_, name_, "p", p_.size(), name, offset, size, std::move(description));
}

void NlpProblem::set_ode(Ode ode) {
  if (ode.xdot.size() != ode.state.size())
    throw std::invalid_argument("model " + name_ + ": the ode needs one derivative per state");
  const std::pair<const std::vector<std::string>*, std::size_t> labels[] = {{&ode.state_names, ode.state.size()},
                                                                           {&ode.state_units, ode.state.size()},
                                                                           {&ode.input_names, ode.input.size()},
                                                                           {&ode.input_units, ode.input.size()}};
  for (const auto& [texts, size] : labels) {
    if (!texts->empty() && texts->size() != size)
      throw std::invalid_argument("model " + name_ + ": the ode's names and units come one per state and input");
    for (const std::string& t : *texts) require_label(t, "model " + name_ + ": ode label");
  }
  ode_ = std::move(ode);
}

void NlpProblem::define_constant(const std::string& name, double value) {
  require_c_identifier(name, "constant name");
  if (!std::isfinite(value)) throw std::invalid_argument("model " + name_ + ": constant " + name + " is not finite");
  constants_.emplace_back(name, value);
}

std::uint64_t NlpProblem::definition_hash() const {
  std::uint64_t h = 0;
  for (unsigned char c : name_) h = combine(h, c);
  h = combine(h, objective_.node()->hash);
  for (Expr g : constraints_) h = combine(h, g.node()->hash);
  for (const auto* v : {&x_lower_, &x_upper_, &x_init_, &g_lower_, &g_upper_, &p_default_}) h = combine(h, *v);
  for (const auto* blocks : {&variable_blocks_, &parameter_blocks_}) {
    for (const Block& b : *blocks) {
      h = combine(h, std::vector{b.name, b.description});
      h = combine(combine(h, b.offset), b.size);
    }
  }
  for (const auto& [name, value] : constants_) {
    for (unsigned char c : name) h = combine(h, c);
    h = combine(h, std::bit_cast<std::uint64_t>(value));
  }
  h = combine(h, g_kinds_);
  if (ode_) {
    for (Expr e : ode_->xdot) h = combine(h, e.node()->hash);
    for (const auto* texts : {&ode_->state_names, &ode_->state_units, &ode_->input_names, &ode_->input_units})
      h = combine(h, *texts);
  }
  return combine(h, p_.size());
}

std::vector<Function> nlp_functions(const NlpProblem& problem) {
  const std::string prefix = problem.name() + "_nlp_";
  const SymbolVector& x = problem.x();
  const SymbolVector& p = problem.p();
  const SymbolVector sigma("sigma", 1);
  const SymbolVector lam_g("lam_g", problem.constraints().size());

  Expr lagrangian = sigma[0] * problem.objective();
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) lagrangian += lam_g[i] * problem.constraints()[i];

  std::vector<Function> functions;
  functions.emplace_back(prefix + "f", std::vector{x, p},
                         std::vector{FunctionOutput::dense("f", {problem.objective()})});
  functions.emplace_back(prefix + "grad_f", std::vector{x, p},
                         std::vector{FunctionOutput::dense("grad_f", gradient(problem.objective(), x.elements()))});
  functions.emplace_back(prefix + "g", std::vector{x, p}, std::vector{FunctionOutput::dense("g", problem.constraints())});
  functions.emplace_back(prefix + "jac_g", std::vector{x, p},
                         std::vector{FunctionOutput::sparse("jac_g", jacobian(problem.constraints(), x.elements()))});
  functions.emplace_back(prefix + "hess_l", std::vector{x, p, sigma, lam_g},
                         std::vector{FunctionOutput::sparse("hess_l", hessian_lower(lagrangian, x.elements()))});
  if (problem.ode()) {
    const auto& ode = *problem.ode();
    functions.emplace_back(prefix + "ode", std::vector{ode.state, ode.input},
                           std::vector{FunctionOutput::dense("xdot", ode.xdot)});
  }
  return functions;
}

EmittedModule emit_nlp_module(const NlpProblem& problem) {
  const std::string prefix = problem.name() + "_nlp";
  const std::string hash = fmt::format("{:016x}", problem.definition_hash());
  std::vector<Function> functions = nlp_functions(problem);
  const std::size_t nnz_jac = functions[3].outputs()[0].values.size();
  const std::size_t nnz_hess = functions[4].outputs()[0].values.size();

  std::string data;
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"x_lower", &problem.x_lower()}, {"x_upper", &problem.x_upper()}, {"g_lower", &problem.g_lower()},
      {"g_upper", &problem.g_upper()}, {"x_init", &problem.x_init()},   {"p_default", &problem.p_default()}};
  std::map<std::string, std::string> fields{
      {"prefix", prefix},
      {"macro_prefix", c_macro_name(prefix)},
      {"model", problem.name()},
      {"hash", hash},
      {"n", std::to_string(problem.x().size())},
      {"m", std::to_string(problem.constraints().size())},
      {"np", std::to_string(problem.p().size())},
      {"nnz_jac_g", std::to_string(nnz_jac)},
      {"nnz_hess_l", std::to_string(nnz_hess)},
      {"jac_g_rows", array_ref(prefix + "_jac_g_row_index", nnz_jac)},
      {"jac_g_cols", array_ref(prefix + "_jac_g_col_index", nnz_jac)},
      {"hess_l_rows", array_ref(prefix + "_hess_l_row_index", nnz_hess)},
      {"hess_l_cols", array_ref(prefix + "_hess_l_col_index", nnz_hess)},
  };
  for (const auto& [name, values] : arrays) {
    const std::string array_name = prefix + "_" + name;
    data += c_array("double", array_name, *values);
    fields[name] = array_ref(array_name, values->size());
  }

  data += block_table(prefix + "_x_blocks", problem.variable_blocks());
  data += block_table(prefix + "_p_blocks", problem.parameter_blocks());
  data += constant_table(prefix + "_constants", problem.constants());
  fields["n_x_blocks"] = std::to_string(problem.variable_blocks().size());
  fields["x_blocks"] = array_ref(prefix + "_x_blocks", problem.variable_blocks().size());
  fields["n_p_blocks"] = std::to_string(problem.parameter_blocks().size());
  fields["p_blocks"] = array_ref(prefix + "_p_blocks", problem.parameter_blocks().size());
  fields["n_constants"] = std::to_string(problem.constants().size());
  fields["constants"] = array_ref(prefix + "_constants", problem.constants().size());
  data += string_table(prefix + "_g_kinds", problem.g_kinds());
  fields["g_kinds"] = any_text(problem.g_kinds()) ? prefix + "_g_kinds" : "NULL";
  const auto* ode = problem.ode() ? &*problem.ode() : nullptr;
  const std::vector<std::string> none;
  const std::pair<const char*, const std::vector<std::string>*> labels[] = {
      {"state_names", ode ? &ode->state_names : &none},
      {"state_units", ode ? &ode->state_units : &none},
      {"input_names", ode ? &ode->input_names : &none},
      {"input_units", ode ? &ode->input_units : &none}};
  for (const auto& [field, texts] : labels) {
    data += string_table(prefix + "_" + field, *texts);
    fields[field] = any_text(*texts) ? prefix + "_" + field : "NULL";
  }
  fields["ode"] = problem.ode() ? prefix + "_ode" : "NULL";
  fields["ode_nx"] = std::to_string(problem.ode() ? problem.ode()->state.size() : 0);
  fields["ode_nu"] = std::to_string(problem.ode() ? problem.ode()->input.size() : 0);

  CModuleSpec spec;
  spec.stem = prefix;
  spec.banner = fmt::format(
      "Generated by rumex-gen from model \"{}\" (definition hash {}). Do not edit: change models/ and "
      "build the regenerate target.",
      problem.name(), hash);
  spec.functions = std::move(functions);
  spec.data = data;
  spec.descriptor = fill_template("descriptor.c.in", fields);
  std::string layout;
  for (const auto& [name, value] : problem.constants()) {
    const bool integral = value == std::floor(value) && std::fabs(value) < 1e15;
    layout += fmt::format("#define {} {}\n", c_macro_name(prefix + "_" + name),
                          integral ? fmt::format("{}", static_cast<long long>(value)) : c_double_literal(value));
  }
  if (!layout.empty()) layout = "/* Settings the module was generated with. */\n" + layout + "\n";
  if (!problem.variable_blocks().empty() || !problem.parameter_blocks().empty())
    layout += fmt::format("/* Where each named block of x and p starts, and its length. */\n{}{}\n",
                         block_macros(prefix, "x", problem.variable_blocks()),
                         block_macros(prefix, "p", problem.parameter_blocks()));
  spec.extra_declarations = fmt::format(
      "{}/* The descriptor: sizes, bounds, functions and patterns of this NLP. */\nextern const rumex_nlp {};\n", layout,
      prefix);
  return emit_c_module(spec);
}

EmittedFile abi_header() { return {"rumex_nlp.h", std::string(template_text("rumex_nlp.h"))}; }

}  // namespace rumex::gen
