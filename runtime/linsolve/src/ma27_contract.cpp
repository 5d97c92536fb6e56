// MA27's contract on SuiteSparse AMD + LDL. The contract is described in
// ma27_contract.h, the use of the caller's arrays in array_layout.hpp.
// Index conventions: the contract is 1-based (Fortran), SuiteSparse and
// everything stored here are 0-based.
#include "rumex/linsolve/ma27_contract.h"

extern "C" {  // ldl.h has no C++ guard of its own
#include <ldl.h>
}

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "array_layout.hpp"
#include "symbolic.hpp"

namespace {

using namespace rumex::linsolve::detail;

constexpr double kDefaultZeroPivot = 1e-14;  // relative to the pivot's row
constexpr int kFactorMagic = 0x4c444c31;     // "LDL1": IW holds a factor
constexpr int kPatternMagic = 0x50415431;    // "PAT1": IW holds a permuted pattern
constexpr int kScratchVectors = 3;           // W holds z, r and dz of the refinement
constexpr int kMaxRefinementSteps = 10;      // each must halve the residual
constexpr double kBackwardErrorGoal = 1e-15;  // a few units of rounding
// Clears INFO and checks the orders every entry point gets.
bool start_call(int n, int nz, int* info) {
  std::fill(info, info + RUMEX_MA27_INFO_LENGTH, 0);
  if (n >= 1 && nz >= 0) return true;
  info[RUMEX_MA27_INFO_FLAG] = n < 1 ? RUMEX_MA27_BAD_N : RUMEX_MA27_BAD_NZ;
  return false;
}

// Whether IW holds the permuted pattern of exactly these triplets and order.
// The layout in the header comes first: only at the same layout are the
// copies where they were written.
bool pattern_is_for(const IntParts& p, int n, int nz, long lnz, const int* irn, const int* icn, const int* order) {
  auto same = [](const int* a, const int* b, int count) { return std::memcmp(a, b, sizeof(int) * count) == 0; };
  return p.header[2] == kPatternMagic && p.header[1] == nz && p.header[3] == n && p.header[4] == lnz &&
         same(p.order, order, n) && same(p.irn, irn, nz) && same(p.icn, icn, nz);
}

bool lengths_suffice(long lnz, int n, int nz, int la, int liw, int* info) {
  const FactorLayout layout = layout_for(n, nz, lnz);
  if (liw < layout.ints_needed) {
    info[RUMEX_MA27_INFO_FLAG] = RUMEX_MA27_LIW_TOO_SMALL;
    info[RUMEX_MA27_INFO_ERROR] = static_cast<int>(layout.ints_needed);
    return false;
  }
  if (la < layout.reals_needed) {
    info[RUMEX_MA27_INFO_FLAG] = RUMEX_MA27_LA_TOO_SMALL;
    info[RUMEX_MA27_INFO_ERROR] = static_cast<int>(layout.reals_needed);
    return false;
  }
  return true;
}

}  // namespace

extern "C" {

void rumex_ma27id(int* ICNTL, double* CNTL) {
  std::fill(ICNTL, ICNTL + RUMEX_MA27_ICNTL_LENGTH, 0);
  std::fill(CNTL, CNTL + RUMEX_MA27_CNTL_LENGTH, 0.0);
  CNTL[0] = 0.1;  // MA27's threshold-pivoting u; accepted, unused (no pivoting here)
  CNTL[2] = kDefaultZeroPivot;
}

void rumex_ma27ad(int* N, int* NZ, const int* IRN, const int* ICN, int* /*IW*/, int* /*LIW*/, int* IKEEP,
                  int* /*IW1*/, int* NSTEPS, int* /*IFLAG*/, int* /*ICNTL*/, double* /*CNTL*/, int* INFO,
                  double* OPS) {
  const int n = *N, nz = *NZ;
  if (!start_call(n, nz, INFO)) return;
  int ignored = 0;
  for (int t = 0; t < nz; ++t) ignored += in_range(IRN[t], ICN[t], n) ? 0 : 1;

  // Temporaries of the analysis only (it runs once per structure).
  std::vector<int> ap(n + 1), ai(std::max(nz, 1)), slot(std::max(nz, 1)), pinv(n), lp(n + 1), flag(n);
  const Analysis analysis = analysis_in(IKEEP, n);
  if (!order_and_analyse(n, nz, IRN, ICN, analysis,
                         {ap.data(), ai.data(), slot.data(), pinv.data(), lp.data(), flag.data()})) {
    INFO[RUMEX_MA27_INFO_FLAG] = RUMEX_MA27_BAD_NZ;
    return;
  }
  const long lnz = factor_nonzeros(analysis, n);
  const FactorLayout layout = layout_for(n, nz, lnz);
  double flops = 0.0;
  for (int k = 0; k < n; ++k) flops += static_cast<double>(analysis.counts[k]) * analysis.counts[k];
  *OPS = flops;
  *NSTEPS = 1;
  INFO[RUMEX_MA27_INFO_FLAG] = ignored ? RUMEX_MA27_INDEX_OUT_OF_RANGE : RUMEX_MA27_OK;
  INFO[RUMEX_MA27_INFO_ERROR] = ignored;
  INFO[RUMEX_MA27_INFO_REALS_NEEDED] = static_cast<int>(layout.reals_needed);
  INFO[RUMEX_MA27_INFO_INTS_NEEDED] = static_cast<int>(layout.ints_needed);
  INFO[RUMEX_MA27_INFO_FACTOR_NONZEROS] = static_cast<int>(lnz);
}

void rumex_ma27bd(int* N, int* NZ, const int* IRN, const int* ICN, double* A, int* LA, int* IW, int* LIW,
                  int* IKEEP, int* /*NSTEPS*/, int* MAXFRT, int* /*IW1*/, int* /*ICNTL*/, double* CNTL,
                  int* INFO) {
  const int n = *N, nz = *NZ;
  if (!start_call(n, nz, INFO)) return;
  const Analysis analysis = analysis_in(IKEEP, n);
  for (int k = 0; k < n; ++k) {
    if (analysis.order[k] < 0 || analysis.order[k] >= n || analysis.counts[k] < 0) {
      INFO[RUMEX_MA27_INFO_FLAG] = RUMEX_MA27_NOT_ANALYSED;
      return;
    }
  }
  const long lnz = factor_nonzeros(analysis, n);
  if (!lengths_suffice(lnz, n, nz, *LA, *LIW, INFO)) return;
  const RealParts r = real_parts(A, n, nz, lnz);
  const IntParts p = int_parts(IW, n, nz, lnz);

  // Ipopt refactorizes the same structure at every iteration: the permuted
  // pattern is rebuilt only when the triplets or the order differ from the
  // ones it was built for (rebuilding was a third of a factorization).
  if (!pattern_is_for(p, n, nz, lnz, IRN, ICN, analysis.order)) {
    std::copy(analysis.order, analysis.order + n, p.order);
    for (int k = 0; k < n; ++k) p.pinv[p.order[k]] = k;
    upper_pattern(n, nz, IRN, ICN, p.pinv, p.ap, p.ai, p.slot);
    std::copy(IRN, IRN + nz, p.irn);
    std::copy(ICN, ICN + nz, p.icn);
    p.header[1] = nz;
    p.header[2] = kPatternMagic;
    p.header[3] = n;
    p.header[4] = static_cast<int>(lnz);
  }
  double* row_scale = r.row_scale;  // largest magnitude in each permuted row
  double* row_sum = r.y;            // sum of magnitudes, until ldl_numeric takes y
  std::fill(row_scale, row_scale + n, 0.0);
  std::fill(row_sum, row_sum + n, 0.0);
  for (int t = 0; t < nz; ++t)
    if (p.slot[t] >= 0) r.ax[p.slot[t]] = r.values[t];
  // Row statistics over the permuted upper triangle, column by column: the
  // column's own maximum and sum stay in registers.
  for (int col = 0; col < n; ++col) {
    double col_scale = row_scale[col], col_sum = row_sum[col];
    for (int q = p.ap[col]; q < p.ap[col + 1]; ++q) {
      const int row = p.ai[q];
      const double magnitude = std::abs(r.ax[q]);
      col_scale = std::max(col_scale, magnitude);
      col_sum += magnitude;
      if (row != col) {
        row_scale[row] = std::max(row_scale[row], magnitude);
        row_sum[row] += magnitude;
      }
    }
    row_scale[col] = col_scale;
    row_sum[col] = col_sum;
  }
  *r.norm = *std::max_element(row_sum, row_sum + n);
  p.lp[0] = 0;
  for (int k = 0; k < n; ++k) p.lp[k + 1] = p.lp[k] + analysis.counts[k];

  // A pivot this small against its own row would make L and the solution
  // meaningless: report it like a zero one, so that Ipopt perturbs the
  // matrix and tries again. Rows, not max|A|: barrier terms make the rows of
  // a KKT matrix differ by many orders of magnitude.
  const double relative_zero = CNTL[2] > 0.0 ? CNTL[2] : kDefaultZeroPivot;
  const int eliminated = ldl_numeric(n, p.ap, p.ai, r.ax, p.lp, analysis.parent, p.lnz, p.li, r.lx, r.d, r.y,
                                     p.pattern, p.flag, nullptr, nullptr);
  int rank = eliminated;
  for (int k = 0; k < eliminated; ++k) {
    if (!(std::abs(r.d[k]) > relative_zero * row_scale[k])) {  // also catches NaN
      rank = k;
      break;
    }
  }
  int negative = 0;
  for (int k = 0; k < rank; ++k) negative += r.d[k] < 0.0 ? 1 : 0;

  p.header[0] = rank == n ? kFactorMagic : 0;
  p.header[1] = nz;
  *MAXFRT = kScratchVectors * n;
  INFO[RUMEX_MA27_INFO_FLAG] = rank == n ? RUMEX_MA27_OK : RUMEX_MA27_SINGULAR;
  INFO[RUMEX_MA27_INFO_ERROR] = rank;
  INFO[RUMEX_MA27_INFO_FACTOR_NONZEROS] = static_cast<int>(lnz);
  INFO[RUMEX_MA27_INFO_NEGATIVE_EIGENVALUES] = negative;
}

void rumex_ma27cd(int* N, double* A, int* /*LA*/, int* IW, int* /*LIW*/, double* W, int* /*MAXFRT*/,
                  double* RHS, int* /*IW1*/, int* /*NSTEPS*/, int* /*ICNTL*/, void* /*unused*/) {
  const int n = *N;
  if (IW[0] != kFactorMagic) return;  // no valid factor: leave RHS as it is
  const int nz = IW[1];
  const int* lp = IW + kHeaderInts + n;
  const long lnz = lp[n];
  const RealParts r = real_parts(A, n, nz, lnz);
  const IntParts p = int_parts(IW, n, nz, lnz);
  double* z = W;             // solution, permuted
  double* residual = W + n;  // b - A z, permuted
  double* correction = W + 2 * n;

  auto apply_inverse = [&](double* v) {
    ldl_lsolve(n, v, p.lp, p.li, r.lx);
    ldl_dsolve(n, v, r.d);
    ldl_ltsolve(n, v, p.lp, p.li, r.lx);
  };
  // v -= (P A P^T) z, from the upper triangle kept in Ax.
  auto subtract_product = [&](double* v) {
    for (int col = 0; col < n; ++col) {
      for (int q = p.ap[col]; q < p.ap[col + 1]; ++q) {
        const int row = p.ai[q];
        v[row] -= r.ax[q] * z[col];
        if (row != col) v[col] -= r.ax[q] * z[row];
      }
    }
  };
  auto max_abs = [n](const double* v) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m = std::max(m, std::abs(v[i]));
    return m;
  };

  // Without pivoting a small pivot can cost digits; iterative refinement
  // against the kept matrix wins them back (static pivoting + refinement, as
  // in MUMPS and PARDISO). Done when the backward error |b - Az| / (|A||z| +
  // |b|) is at rounding level, or a step no longer halves the residual; a
  // step that made it worse is taken back. (Measured with callgrind over the
  // NMPC tour: stopping at rounding level instead of always refining once
  // saves 9 % of all instructions.)
  ldl_perm(n, z, RHS, p.order);
  apply_inverse(z);
  const double b_norm = max_abs(RHS);
  double previous = 0.0;
  for (int step = 0; step <= kMaxRefinementSteps; ++step) {
    ldl_perm(n, residual, RHS, p.order);
    subtract_product(residual);
    const double now = max_abs(residual);
    if (step > 0 && now > previous) {
      for (int i = 0; i < n; ++i) z[i] -= correction[i];
      break;
    }
    const bool converged = now <= kBackwardErrorGoal * (*r.norm * max_abs(z) + b_norm);
    if (converged || (step > 0 && now > 0.5 * previous) || step == kMaxRefinementSteps) break;
    previous = now;
    std::copy(residual, residual + n, correction);
    apply_inverse(correction);
    for (int i = 0; i < n; ++i) z[i] += correction[i];
  }
  ldl_permt(n, RHS, z, p.order);
}

}  // extern "C"
