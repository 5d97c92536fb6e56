// A parametric nonlinear program written with symbols, and its translation into
// the five functions of the ABI (f, grad_f, g, jac_g, hess_l) plus a descriptor.
// Nothing here knows what the variables mean: a model gives them meaning.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rumex/gen/c_emitter.hpp"
#include "rumex/gen/function.hpp"

namespace rumex::gen {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

//   minimize f(x; p)  s.t.  g_lower <= g(x; p) <= g_upper,  x_lower <= x <= x_upper
class NlpProblem {
 public:
  // `name` becomes the C prefix "<name>_nlp". n variables, np parameters.
  NlpProblem(std::string name, std::size_t n, std::size_t np);

  const std::string& name() const { return name_; }
  const SymbolVector& x() const { return x_; }
  const SymbolVector& p() const { return p_; }

  void set_objective(Expr f) { objective_ = f; }
  void set_variable(std::size_t i, double lower, double upper, double initial);
  // Returns its row. `kind` says what the row is ("dynamics", "turning
  // radius", ...; words, no quotes), emitted as the descriptor's g_kinds so
  // that a runtime can evaluate the rows of a kind without knowing the model.
  std::size_t add_constraint(Expr g, double lower, double upper, std::string kind = {});
  void set_parameter_default(std::size_t i, double value);

  // Names a stretch of x or p, so that the module's header tells a runtime
  // where each block lives (<PREFIX>_X_<NAME>, <PREFIX>_P_<NAME> and _SIZE)
  // and nobody does index arithmetic by hand. Blocks must not overlap.
  // `description` says what the block's elements are, in order (e.g. "per
  // slot: centre x, centre y, radius, enabled"): emitted in the descriptor's
  // table and as a comment beside the block's macros. Printable ASCII
  // without quotes, backslashes or "*/".
  struct Block {
    std::string name;
    std::size_t offset = 0;
    std::size_t size = 0;
    std::string description;
  };
  void name_variables(const std::string& name, std::size_t offset, std::size_t size, std::string description = {});
  void name_parameters(const std::string& name, std::size_t offset, std::size_t size, std::string description = {});
  // For optimal-control problems: the continuous model dx/dt = f(state, input)
  // the NLP discretises, emitted as <prefix>_ode so simulators integrate the
  // very model the controller predicts with. `xdot` uses only `state`, `input`.
  struct Ode {
    SymbolVector state;
    SymbolVector input;
    std::vector<Expr> xdot;
    // Optional, one each per state and input (or none): e.g. "v", "m/s".
    std::vector<std::string> state_names, state_units, input_names, input_units;
  };
  void set_ode(Ode ode);
  const std::optional<Ode>& ode() const { return ode_; }

  // A named number for the header, e.g. the horizon: #define <PREFIX>_<NAME> value.
  void define_constant(const std::string& name, double value);
  const std::vector<std::pair<std::string, double>>& constants() const { return constants_; }
  const std::vector<Block>& variable_blocks() const { return variable_blocks_; }
  const std::vector<Block>& parameter_blocks() const { return parameter_blocks_; }

  Expr objective() const { return objective_; }
  const std::vector<Expr>& constraints() const { return constraints_; }
  const std::vector<double>& x_lower() const { return x_lower_; }
  const std::vector<double>& x_upper() const { return x_upper_; }
  const std::vector<double>& x_init() const { return x_init_; }
  const std::vector<double>& g_lower() const { return g_lower_; }
  const std::vector<double>& g_upper() const { return g_upper_; }
  const std::vector<std::string>& g_kinds() const { return g_kinds_; }
  const std::vector<double>& p_default() const { return p_default_; }

  // Changes whenever anything above changes; independent of build history.
  std::uint64_t definition_hash() const;

 private:
  std::string name_;
  SymbolVector x_;
  SymbolVector p_;
  Expr objective_;
  std::vector<Expr> constraints_;
  std::vector<double> x_lower_, x_upper_, x_init_, g_lower_, g_upper_, p_default_;
  std::vector<std::string> g_kinds_;
  std::vector<Block> variable_blocks_, parameter_blocks_;
  std::vector<std::pair<std::string, double>> constants_;
  std::optional<Ode> ode_;
};

// f(x,p), grad_f(x,p), g(x,p), jac_g(x,p) and hess_l(x,p,sigma,lam_g), named
// "<name>_nlp_<what>" with the output named <what>.
std::vector<Function> nlp_functions(const NlpProblem& problem);

// The module "<name>_nlp.{h,c}" with its `const rumex_nlp <name>_nlp` descriptor.
EmittedModule emit_nlp_module(const NlpProblem& problem);

// rumex_nlp.h, the ABI header every module includes.
EmittedFile abi_header();

}  // namespace rumex::gen
