#include "rumex/dtsp/planner.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp {

OneCoreScope::OneCoreScope() : previous_(detail::one_core_only) { detail::one_core_only = true; }

OneCoreScope::~OneCoreScope() { detail::one_core_only = previous_; }

}  // namespace rumex::dtsp
