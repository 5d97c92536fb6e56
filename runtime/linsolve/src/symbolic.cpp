#include "symbolic.hpp"

#include <amd.h>
extern "C" {  // ldl.h, unlike amd.h, has no C++ guard of its own
#include <ldl.h>
}

#include <algorithm>

namespace rumex::linsolve::detail {

void upper_pattern(int n, int nz, const int* irn, const int* icn, const int* pinv, int* ap, int* ai, int* slot) {
  std::fill(ap, ap + n + 1, 0);
  auto column_of = [&](int t, int& row, int& col) {
    int i = irn[t] - 1, j = icn[t] - 1;
    if (pinv) i = pinv[i], j = pinv[j];
    row = std::min(i, j);
    col = std::max(i, j);
  };
  for (int t = 0; t < nz; ++t) {
    if (!in_range(irn[t], icn[t], n)) continue;
    int row, col;
    column_of(t, row, col);
    ++ap[col + 1];
  }
  for (int k = 0; k < n; ++k) ap[k + 1] += ap[k];
  // ap[k] is where column k starts. Filling moves each start to the column's
  // end, which is where the next column starts: one shift restores ap.
  for (int t = 0; t < nz; ++t) {
    if (!in_range(irn[t], icn[t], n)) {
      slot[t] = -1;
      continue;
    }
    int row, col;
    column_of(t, row, col);
    const int position = ap[col]++;
    ai[position] = row;
    slot[t] = position;
  }
  for (int k = n; k > 0; --k) ap[k] = ap[k - 1];
  ap[0] = 0;
}

bool order_and_analyse(int n, int nz, const int* irn, const int* icn, Analysis out, SymbolicScratch s) {
  upper_pattern(n, nz, irn, icn, nullptr, s.ap, s.ai, s.slot);
  double info[AMD_INFO];
  const int status = amd_order(n, s.ap, s.ai, out.order, nullptr, info);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) return false;
  for (int k = 0; k < n; ++k) s.pinv[out.order[k]] = k;
  upper_pattern(n, nz, irn, icn, s.pinv, s.ap, s.ai, s.slot);
  ldl_symbolic(n, s.ap, s.ai, s.lp, out.parent, out.counts, s.flag, nullptr, nullptr);
  return true;
}

}  // namespace rumex::linsolve::detail
