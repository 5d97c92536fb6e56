// How the MA27 contract's arrays are used (see ma27_contract.h):
//   IKEEP[3N]: [order P | elimination tree | column counts of L]
//   A:  [values NZ | D N | L N_L | Ax NZ | Y N | row scale N | norm 1]
//   IW: [header 5 | P N | Lp N+1 | Li N_L | Pinv N | Pattern N | Flag N |
//        Lnz N | Ap N+1 | Ai NZ | slot NZ | IRN NZ | ICN NZ]
// The solve needs the header, P, Lp, Li, Ap, Ai of IW and D, L, Ax, norm of A.
#pragma once

namespace rumex::linsolve::detail {

// [factor magic, NZ, pattern magic, N, N_L]: the last three say that Pinv,
// Ap, Ai and slot were built, at this layout, for the triplets kept in IRN,
// ICN and the order P, so that a refactorization of the same structure can
// reuse them.
constexpr int kHeaderInts = 5;

struct Analysis {
  int* order;   // P[k] = original row eliminated k-th
  int* parent;  // elimination tree of the permuted matrix, -1 at roots
  int* counts;  // nonzeros below the diagonal in each column of L
};

inline Analysis analysis_in(int* ikeep, int n) { return {ikeep, ikeep + n, ikeep + 2 * n}; }

inline long factor_nonzeros(const Analysis& a, int n) {
  long total = 0;
  for (int k = 0; k < n; ++k) total += a.counts[k];
  return total;
}

struct FactorLayout {
  long reals_needed;
  long ints_needed;
};

inline FactorLayout layout_for(long n, long nz, long lnz) {
  return {nz + n + lnz + nz + 2 * n + 1, kHeaderInts + n + (n + 1) + lnz + 4 * n + (n + 1) + 4 * nz};
}

struct RealParts {
  double *values, *d, *lx, *ax, *y, *row_scale, *norm;  // norm: max row sum of |A|
};

struct IntParts {
  int *header, *order, *lp, *li, *pinv, *pattern, *flag, *lnz, *ap, *ai, *slot, *irn, *icn;
};

inline RealParts real_parts(double* a, long n, long nz, long lnz) {
  RealParts r{};
  r.values = a;
  r.d = r.values + nz;
  r.lx = r.d + n;
  r.ax = r.lx + lnz;
  r.y = r.ax + nz;
  r.row_scale = r.y + n;
  r.norm = r.row_scale + n;
  return r;
}

inline IntParts int_parts(int* iw, long n, long nz, long lnz) {
  IntParts p{};
  p.header = iw;
  p.order = iw + kHeaderInts;
  p.lp = p.order + n;
  p.li = p.lp + (n + 1);
  p.pinv = p.li + lnz;
  p.pattern = p.pinv + n;
  p.flag = p.pattern + n;
  p.lnz = p.flag + n;
  p.ap = p.lnz + n;
  p.ai = p.ap + (n + 1);
  p.slot = p.ai + nz;
  p.irn = p.slot + nz;
  p.icn = p.irn + nz;
  return p;
}

}  // namespace rumex::linsolve::detail
