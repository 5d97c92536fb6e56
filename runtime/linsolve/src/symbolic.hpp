// Patterns, the fill-reducing order and the symbolic factor of the analysis.
#pragma once

#include "array_layout.hpp"

namespace rumex::linsolve::detail {

inline bool in_range(int row, int col, int n) { return row >= 1 && row <= n && col >= 1 && col <= n; }

// The upper triangle of P A P^T in compressed columns, as LDL wants it:
// entry t of the 1-based triplets lands in column max(pinv[i], pinv[j]) at
// position slot[t] (-1 for an out-of-range entry). pinv == nullptr: P = I.
void upper_pattern(int n, int nz, const int* irn, const int* icn, const int* pinv, int* ap, int* ai, int* slot);

// Workspace for order_and_analyse: ap[n+1], ai[nz], slot[nz], pinv[n], lp[n+1], flag[n].
struct SymbolicScratch {
  int *ap, *ai, *slot, *pinv, *lp, *flag;
};

// AMD order, then LDL's elimination tree and column counts, all into `out`.
// False if AMD fails (out of memory).
//
// Why no constraint on the order (e.g. CAMD with the multipliers last, which
// would make the no-pivoting LDL^T safer): measured on the NMPC's KKT matrix
// (488 rows), multipliers last grows L from 1.3 k to 24.9 k nonzeros, the
// multipliers' Schur complement being dense. Refinement in the solve and
// Ipopt's regularization on a reported tiny pivot cost far less.
bool order_and_analyse(int n, int nz, const int* irn, const int* icn, Analysis out, SymbolicScratch scratch);

}  // namespace rumex::linsolve::detail
