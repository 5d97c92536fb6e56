// Reverse-mode symbolic differentiation over the operation table's partials.
#include "rumex/gen/derivatives.hpp"

#include <stdexcept>
#include <unordered_map>

#include "rumex/gen/ops.hpp"

namespace rumex::gen {
namespace {

// Nodes reachable from `root` with every node after its arguments.
std::vector<const Node*> topological_order(const Node* root) {
  std::vector<const Node*> order;
  std::unordered_map<const Node*, bool> visited;
  std::vector<std::pair<const Node*, int>> stack{{root, 0}};
  visited[root] = true;
  while (!stack.empty()) {
    auto& [node, next_arg] = stack.back();
    if (next_arg < node->arity) {
      const Node* child = node->args[next_arg++];
      if (!visited[child]) {
        visited[child] = true;
        stack.emplace_back(child, 0);
      }
    } else {
      order.push_back(node);
      stack.pop_back();
    }
  }
  return order;
}

std::unordered_map<const Node*, std::size_t> index_symbols(std::span<const Expr> wrt) {
  std::unordered_map<const Node*, std::size_t> index;
  for (std::size_t j = 0; j < wrt.size(); ++j) {
    if (!wrt[j].is_symbol()) throw std::invalid_argument("differentiate with respect to symbols only, got " + to_string(wrt[j]));
    if (!index.emplace(wrt[j].node(), j).second)
      throw std::invalid_argument("symbol listed twice in wrt: " + to_string(wrt[j]));
  }
  return index;
}

}  // namespace

std::vector<Expr> gradient(Expr f, std::span<const Expr> wrt) {
  const auto symbol_index = index_symbols(wrt);
  const std::vector<const Node*> order = topological_order(f.node());

  // Only nodes that depend on a wrt symbol carry adjoints; the rest (parameters,
  // constants) would only produce terms that are multiplied by zero later.
  std::unordered_map<const Node*, std::size_t> position;
  std::vector<char> depends(order.size(), 0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Node* n = order[i];
    position.emplace(n, i);
    if (n->op == OpCode::kSymbol) {
      depends[i] = symbol_index.count(n) ? 1 : 0;
    } else {
      for (int a = 0; a < n->arity; ++a) depends[i] |= depends[position.at(n->args[a])];
    }
  }

  std::vector<Expr> adjoint(order.size(), Expr(0.0));
  adjoint.back() = Expr(1.0);  // the root comes last
  for (std::size_t i = order.size(); i-- > 0;) {
    const Node* n = order[i];
    if (!depends[i] || adjoint[i].is_constant(0.0) || n->arity == 0) continue;
    const OpInfo& info = op_info(n->op);
    for (int a = 0; a < n->arity; ++a) {
      const std::size_t child = position.at(n->args[a]);
      if (!depends[child]) continue;
      const Expr partial = info.partial(Expr(n), a);
      if (partial.is_constant(0.0)) continue;
      adjoint[child] = adjoint[child] + adjoint[i] * partial;
    }
  }

  std::vector<Expr> result(wrt.size(), Expr(0.0));
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i]->op == OpCode::kSymbol) {
      if (auto it = symbol_index.find(order[i]); it != symbol_index.end()) result[it->second] = adjoint[i];
    }
  }
  return result;
}

SparseMatrix jacobian(std::span<const Expr> outputs, std::span<const Expr> wrt) {
  SparseMatrix jac{outputs.size(), wrt.size(), {}};
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::vector<Expr> row = gradient(outputs[i], wrt);
    for (std::size_t j = 0; j < row.size(); ++j)
      if (!row[j].is_constant(0.0)) jac.entries.push_back({i, j, row[j]});
  }
  return jac;
}

SparseMatrix hessian_lower(Expr f, std::span<const Expr> wrt) {
  const std::vector<Expr> grad = gradient(f, wrt);
  SparseMatrix hess{wrt.size(), wrt.size(), {}};
  for (std::size_t i = 0; i < grad.size(); ++i) {
    if (grad[i].is_constant()) continue;
    const std::vector<Expr> row = gradient(grad[i], wrt.subspan(0, i + 1));
    for (std::size_t j = 0; j <= i; ++j)
      if (!row[j].is_constant(0.0)) hess.entries.push_back({i, j, row[j]});
  }
  return hess;
}

}  // namespace rumex::gen
