// Exact symbolic derivatives: reverse-mode gradients, sparse Jacobians and the
// lower triangle of Hessians, all as expressions in the same hash-consed DAG.
//
// Sparsity is structural: an entry is present unless simplification proves it
// zero, so patterns are exact for the expressions as built.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "rumex/gen/expr.hpp"

namespace rumex::gen {

struct SparseEntry {
  std::size_t row;
  std::size_t col;
  Expr value;
};

// A sparse matrix of expressions in coordinate form, entries sorted by (row, col).
struct SparseMatrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<SparseEntry> entries;
};

// d f / d wrt[j] for every j, by one reverse sweep over f's DAG.
// `wrt` must hold distinct symbols; parameters not in `wrt` are constants here.
std::vector<Expr> gradient(Expr f, std::span<const Expr> wrt);

// d outputs[i] / d wrt[j], structurally nonzero entries only.
SparseMatrix jacobian(std::span<const Expr> outputs, std::span<const Expr> wrt);

// The lower triangle (row >= col) of d^2 f / d wrt^2, by reverse over reverse.
SparseMatrix hessian_lower(Expr f, std::span<const Expr> wrt);

}  // namespace rumex::gen
