// A Function: named dense inputs (symbol vectors) mapped to named outputs, each
// dense or sparse. It is the unit the C emitter turns into one C function.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rumex/gen/derivatives.hpp"
#include "rumex/gen/expr.hpp"

namespace rumex::gen {

// Coordinates of the nonzeros of a sparse output, in the order of its values.
struct Sparsity {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<int> row_index;
  std::vector<int> col_index;
};

struct FunctionOutput {
  std::string name;
  std::vector<Expr> values;          // dense: all elements; sparse: the nonzeros
  std::optional<Sparsity> sparsity;  // absent for dense outputs

  static FunctionOutput dense(std::string name, std::vector<Expr> values);
  static FunctionOutput sparse(std::string name, const SparseMatrix& matrix);
};

class Function {
 public:
  // Names must be C identifiers, distinct, and not "w" (the work array).
  // Throws std::invalid_argument otherwise.
  Function(std::string name, std::vector<SymbolVector> inputs, std::vector<FunctionOutput> outputs);

  const std::string& name() const { return name_; }
  const std::vector<SymbolVector>& inputs() const { return inputs_; }
  const std::vector<FunctionOutput>& outputs() const { return outputs_; }

  // Numeric evaluation by the interpreter: one span per input (sizes must
  // match), returns one vector per output (the nonzeros for sparse outputs).
  std::vector<std::vector<double>> evaluate(const std::vector<std::vector<double>>& inputs) const;

 private:
  std::string name_;
  std::vector<SymbolVector> inputs_;
  std::vector<FunctionOutput> outputs_;
};

// Throws std::invalid_argument unless `name` is a valid C identifier.
void require_c_identifier(const std::string& name, const std::string& what);

}  // namespace rumex::gen
