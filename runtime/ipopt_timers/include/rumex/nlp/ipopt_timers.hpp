// Ipopt 3.11 times every step of every iteration with getrusage(), a system
// call. On the 2-core virtual machines we benchmark on, those calls cost
// about half of a warm-started NMPC solve (see benchmarks/RESULTS.md), and
// Ipopt 3.11 has no option to turn them off.
//
// This library defines Ipopt's three clock functions (Ipopt::CpuTime,
// SysTime, WallclockTime) itself. Loaded before libipopt (rumex::nlp links it
// first), its definitions take the place of Ipopt's for the whole process,
// and the clock they read can be chosen at run time:
//   kStock:     what Ipopt itself does (getrusage user and system time);
//   kWallclock: the vDSO monotonic clock, no system call. Ipopt's timing
//               statistics and its max_cpu_time then measure wall time.
#pragma once

namespace rumex::nlp {

enum class IpoptClock { kStock, kWallclock };

// Process-wide; the default is kWallclock. Safe to call at any time.
void set_ipopt_clock(IpoptClock clock);
IpoptClock ipopt_clock();

// True when Ipopt's calls reach these definitions rather than Ipopt's own
// (false if libipopt was loaded first, e.g. linked ahead of rumex).
bool ipopt_clock_is_ours();

}  // namespace rumex::nlp
