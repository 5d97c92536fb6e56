#include "suitesparse_registration.hpp"

#include <HSLLoader.h>

#include <chrono>
#include <mutex>

#include "rumex/linsolve/ma27_contract.h"

namespace rumex::nlp {
namespace {

thread_local double t_seconds_inside = 0.0;

// Adds the wall time of one call to this thread's account (steady_clock
// reads the vDSO: no system call).
class Timed {
 public:
  Timed() : start_(std::chrono::steady_clock::now()) {}
  ~Timed() { t_seconds_inside += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

void ma27ad_for_ipopt(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, ipfint* IW, ipfint* LIW,
                      ipfint* IKEEP, ipfint* IW1, ipfint* NSTEPS, ipfint* IFLAG, ipfint* ICNTL, double* CNTL,
                      ipfint* INFO, double* OPS) {
  Timed timed;
  rumex_ma27ad(N, NZ, IRN, ICN, IW, LIW, IKEEP, IW1, NSTEPS, IFLAG, ICNTL, CNTL, INFO, OPS);
}

void ma27bd_for_ipopt(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, double* A, ipfint* LA,
                      ipfint* IW, ipfint* LIW, ipfint* IKEEP, ipfint* NSTEPS, ipfint* MAXFRT, ipfint* IW1,
                      ipfint* ICNTL, double* CNTL, ipfint* INFO) {
  Timed timed;
  rumex_ma27bd(N, NZ, IRN, ICN, A, LA, IW, LIW, IKEEP, NSTEPS, MAXFRT, IW1, ICNTL, CNTL, INFO);
}

// Ipopt 3.11's loader declares MA27CD's last argument as CNTL; ours ignores it.
void ma27cd_for_ipopt(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W, ipfint* MAXFRT,
                      double* RHS, ipfint* IW1, ipfint* NSTEPS, ipfint* ICNTL, double* CNTL) {
  Timed timed;
  rumex_ma27cd(N, A, LA, IW, LIW, W, MAXFRT, RHS, IW1, NSTEPS, ICNTL, CNTL);
}

}  // namespace

void register_suitesparse_with_ipopt() {
  static std::once_flag once;
  std::call_once(once,
                 [] { LSL_setMA27(&ma27ad_for_ipopt, &ma27bd_for_ipopt, &ma27cd_for_ipopt, &rumex_ma27id); });
}

double suitesparse_seconds_on_this_thread() { return t_seconds_inside; }

}  // namespace rumex::nlp
