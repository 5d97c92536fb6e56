// A sparse symmetric (indefinite) LDL^T with a fill-reducing order, for C++
// callers: the same code Ipopt calls through the MA27 contract
// (ma27_contract.h), with the workspaces owned here.
//
//   SparseLdlt ldlt(3, {0, 1, 2, 2}, {0, 1, 2, 0});  // pattern, 0-based, one triangle
//   ldlt.factorize({4.0, -1.0, 2.0, 1.0});            // values in the same order
//   ldlt.negative_eigenvalues();                      // 1
//   ldlt.solve(rhs);                                  // in place
//
// No pivoting: a zero or tiny pivot makes factorize() return kSingular. One
// object is not for two threads at once; two objects are independent.
#pragma once

#include <span>
#include <vector>

namespace rumex::linsolve {

enum class FactorStatus { kOk, kSingular };

class SparseLdlt {
 public:
  // Analysis of the pattern: entries (rows[t], cols[t]), 0-based, from either
  // triangle; duplicates are summed. Throws std::invalid_argument for an index
  // outside [0, n) or n < 1.
  SparseLdlt(int n, std::span<const int> rows, std::span<const int> cols);

  // values[t] belongs to entry t of the pattern.
  FactorStatus factorize(std::span<const double> values);

  // Valid after factorize() returned kOk.
  int negative_eigenvalues() const { return negative_eigenvalues_; }
  int rank() const { return rank_; }  // pivots eliminated before a zero one
  long factor_nonzeros() const { return factor_nonzeros_; }

  // Overwrites b [n] with the solution of A x = b. Requires a kOk factorization.
  void solve(std::span<double> b);

  int size() const { return n_; }

 private:
  int n_;
  std::vector<int> rows_1based_, cols_1based_;
  std::vector<int> icntl_;
  std::vector<double> cntl_;
  std::vector<int> ikeep_, iw_;
  std::vector<double> a_, w_;
  int negative_eigenvalues_ = 0;
  int rank_ = 0;
  long factor_nonzeros_ = 0;
  bool factored_ = false;
};

}  // namespace rumex::linsolve
