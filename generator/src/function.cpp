// Function construction (with name checks) and interpreted evaluation.
#include "rumex/gen/function.hpp"

#include <cctype>
#include <set>
#include <stdexcept>

#include "rumex/gen/tape.hpp"

namespace rumex::gen {

void require_c_identifier(const std::string& name, const std::string& what) {
  bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw std::invalid_argument(what + " '" + name + "' is not a C identifier");
}

FunctionOutput FunctionOutput::dense(std::string name, std::vector<Expr> values) {
  return FunctionOutput{std::move(name), std::move(values), std::nullopt};
}

FunctionOutput FunctionOutput::sparse(std::string name, const SparseMatrix& matrix) {
  FunctionOutput out{std::move(name), {}, Sparsity{matrix.rows, matrix.cols, {}, {}}};
  for (const SparseEntry& e : matrix.entries) {
    out.values.push_back(e.value);
    out.sparsity->row_index.push_back(static_cast<int>(e.row));
    out.sparsity->col_index.push_back(static_cast<int>(e.col));
  }
  return out;
}

Function::Function(std::string name, std::vector<SymbolVector> inputs, std::vector<FunctionOutput> outputs)
    : name_(std::move(name)), inputs_(std::move(inputs)), outputs_(std::move(outputs)) {
  require_c_identifier(name_, "function name");
  std::set<std::string> names{"w"};
  for (const auto& in : inputs_) {
    require_c_identifier(in.name(), "input name");
    if (!names.insert(in.name()).second)
      throw std::invalid_argument("function " + name_ + ": name '" + in.name() + "' is used twice or is reserved");
  }
  for (const auto& out : outputs_) {
    require_c_identifier(out.name, "output name");
    if (!names.insert(out.name).second)
      throw std::invalid_argument("function " + name_ + ": name '" + out.name + "' is used twice or is reserved");
  }
}

std::vector<std::vector<double>> Function::evaluate(const std::vector<std::vector<double>>& inputs) const {
  if (inputs.size() != inputs_.size())
    throw std::invalid_argument("function " + name_ + " takes " + std::to_string(inputs_.size()) + " inputs");
  std::vector<const double*> pointers;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].size() != inputs_[i].size())
      throw std::invalid_argument("function " + name_ + ": input " + inputs_[i].name() + " needs " +
                                  std::to_string(inputs_[i].size()) + " values");
    pointers.push_back(inputs[i].data());
  }
  const Tape tape = record_tape(*this);
  std::vector<std::vector<double>> outputs;
  std::vector<double> work;
  run_tape(tape, pointers, outputs, work);
  return outputs;
}

}  // namespace rumex::gen
