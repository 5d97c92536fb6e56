#include "suitesparse_registration.hpp"

#include <HSLLoader.h>

#include <mutex>

#include "rumex/linsolve/ma27_contract.h"

namespace rumex::nlp {
namespace {

// Ipopt 3.11's loader declares MA27CD's last argument as CNTL; ours ignores it.
// An adapter with the loader's exact type keeps the call well-defined.
void ma27cd_for_ipopt(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W, ipfint* MAXFRT,
                      double* RHS, ipfint* IW1, ipfint* NSTEPS, ipfint* ICNTL, double* CNTL) {
  rumex_ma27cd(N, A, LA, IW, LIW, W, MAXFRT, RHS, IW1, NSTEPS, ICNTL, CNTL);
}

}  // namespace

void register_suitesparse_with_ipopt() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&rumex_ma27ad, &rumex_ma27bd, &ma27cd_for_ipopt, &rumex_ma27id); });
}

}  // namespace rumex::nlp
