// SparseLdlt: owns the arrays the MA27 contract works in and calls it the
// way Ipopt does, so tests of this class test what Ipopt runs.
#include "rumex/linsolve/sparse_ldlt.hpp"

#include <stdexcept>
#include <string>

#include "rumex/linsolve/ma27_contract.h"

namespace rumex::linsolve {

SparseLdlt::SparseLdlt(int n, std::span<const int> rows, std::span<const int> cols)
    : n_(n), icntl_(RUMEX_MA27_ICNTL_LENGTH), cntl_(RUMEX_MA27_CNTL_LENGTH) {
  if (n < 1) throw std::invalid_argument("SparseLdlt: the matrix needs at least one row, got n = " + std::to_string(n));
  if (rows.size() != cols.size())
    throw std::invalid_argument("SparseLdlt: " + std::to_string(rows.size()) + " row indices but " +
                                std::to_string(cols.size()) + " column indices");
  for (std::size_t t = 0; t < rows.size(); ++t) {
    if (rows[t] < 0 || rows[t] >= n || cols[t] < 0 || cols[t] >= n)
      throw std::invalid_argument("SparseLdlt: entry " + std::to_string(t) + " at (" + std::to_string(rows[t]) +
                                  ", " + std::to_string(cols[t]) + ") is outside a " + std::to_string(n) +
                                  "-row matrix");
    rows_1based_.push_back(rows[t] + 1);
    cols_1based_.push_back(cols[t] + 1);
  }
  rumex_ma27id(icntl_.data(), cntl_.data());
  int nz = static_cast<int>(rows_1based_.size());
  int liw = 1, nsteps = 0, iflag = 0;
  int info[RUMEX_MA27_INFO_LENGTH];
  double ops = 0.0;
  ikeep_.resize(3 * static_cast<std::size_t>(n));
  iw_.resize(1);
  rumex_ma27ad(&n_, &nz, rows_1based_.data(), cols_1based_.data(), iw_.data(), &liw, ikeep_.data(), nullptr,
               &nsteps, &iflag, icntl_.data(), cntl_.data(), info, &ops);
  if (info[RUMEX_MA27_INFO_FLAG] != RUMEX_MA27_OK)
    throw std::invalid_argument("SparseLdlt: analysis failed with flag " + std::to_string(info[0]));
  iw_.resize(info[RUMEX_MA27_INFO_INTS_NEEDED]);
  a_.resize(info[RUMEX_MA27_INFO_REALS_NEEDED]);
  w_.resize(3 * static_cast<std::size_t>(n));
  factor_nonzeros_ = info[RUMEX_MA27_INFO_FACTOR_NONZEROS];
}

FactorStatus SparseLdlt::factorize(std::span<const double> values) {
  if (values.size() != rows_1based_.size())
    throw std::invalid_argument("SparseLdlt::factorize: " + std::to_string(values.size()) + " values for " +
                                std::to_string(rows_1based_.size()) + " entries");
  int nz = static_cast<int>(values.size());
  int nsteps = 1, maxfrt = 0;
  int info[RUMEX_MA27_INFO_LENGTH];
  for (;;) {
    std::copy(values.begin(), values.end(), a_.begin());
    int la = static_cast<int>(a_.size()), liw = static_cast<int>(iw_.size());
    rumex_ma27bd(&n_, &nz, rows_1based_.data(), cols_1based_.data(), a_.data(), &la, iw_.data(), &liw,
                 ikeep_.data(), &nsteps, &maxfrt, nullptr, icntl_.data(), cntl_.data(), info);
    // A re-ordering (rows with a negligible diagonal go last) may need more room.
    if (info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_LA_TOO_SMALL) a_.resize(info[RUMEX_MA27_INFO_ERROR]);
    else if (info[RUMEX_MA27_INFO_FLAG] == RUMEX_MA27_LIW_TOO_SMALL) iw_.resize(info[RUMEX_MA27_INFO_ERROR]);
    else break;
  }
  factor_nonzeros_ = info[RUMEX_MA27_INFO_FACTOR_NONZEROS];
  const int flag = info[RUMEX_MA27_INFO_FLAG];
  if (flag != RUMEX_MA27_OK && flag != RUMEX_MA27_SINGULAR)
    throw std::logic_error("SparseLdlt::factorize: unexpected flag " + std::to_string(flag));
  rank_ = info[RUMEX_MA27_INFO_ERROR];
  negative_eigenvalues_ = info[RUMEX_MA27_INFO_NEGATIVE_EIGENVALUES];
  factored_ = flag == RUMEX_MA27_OK;
  return factored_ ? FactorStatus::kOk : FactorStatus::kSingular;
}

void SparseLdlt::solve(std::span<double> b) {
  if (!factored_) throw std::logic_error("SparseLdlt::solve: no successful factorization");
  if (static_cast<int>(b.size()) != n_)
    throw std::invalid_argument("SparseLdlt::solve: right-hand side of " + std::to_string(b.size()) +
                                " values for " + std::to_string(n_) + " rows");
  int la = static_cast<int>(a_.size()), liw = static_cast<int>(iw_.size());
  int maxfrt = static_cast<int>(w_.size()), nsteps = 1;
  rumex_ma27cd(&n_, a_.data(), &la, iw_.data(), &liw, w_.data(), &maxfrt, b.data(), nullptr, &nsteps,
               icntl_.data(), nullptr);
}

}  // namespace rumex::linsolve
