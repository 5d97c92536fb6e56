// Controller settings for tests: no wall-time budget, so that every outcome
// is decided by iterations and never by the machine's speed.
#pragma once

#include "rumex/nmpc/nmpc_controller.hpp"

namespace rumex::test {

inline nmpc::NmpcSettings untimed() {
  nmpc::NmpcSettings s;
  s.time_budget_s = 0.0;
  return s;
}

}  // namespace rumex::test
