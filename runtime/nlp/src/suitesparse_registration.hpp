// Puts rumex's SuiteSparse LDL^T (runtime/linsolve) under Ipopt's
// "linear_solver ma27", through the HSL loader Debian's Ipopt 3.11 ships.
#pragma once

namespace rumex::nlp {

// Idempotent and thread-safe; the registration is process-wide (Ipopt keeps
// one MA27 function table), the solver state is not (it lives per solve).
void register_suitesparse_with_ipopt();

// Wall time this thread has spent inside the registered analysis,
// factorization and solve calls so far; differences give a solve's share.
double suitesparse_seconds_on_this_thread();

}  // namespace rumex::nlp
