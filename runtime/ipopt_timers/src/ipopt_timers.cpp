#include "rumex/nlp/ipopt_timers.hpp"

#include <dlfcn.h>
#include <sys/resource.h>
#include <time.h>

#include <atomic>

// Ipopt's own declarations (IpUtils.hpp), redefined here.
namespace Ipopt {
double CpuTime();
double SysTime();
double WallclockTime();
}  // namespace Ipopt

namespace rumex::nlp {
namespace {

std::atomic<IpoptClock> g_clock{IpoptClock::kWallclock};

double monotonic_seconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

}  // namespace

void set_ipopt_clock(IpoptClock clock) { g_clock.store(clock, std::memory_order_relaxed); }
IpoptClock ipopt_clock() { return g_clock.load(std::memory_order_relaxed); }

bool ipopt_clock_is_ours() {
  // The address this library sees for Ipopt::CpuTime is the one the dynamic
  // linker hands to everybody, libipopt included: the first definition.
  Dl_info resolved{}, self{};
  if (!dladdr(reinterpret_cast<void*>(&Ipopt::CpuTime), &resolved)) return false;
  if (!dladdr(reinterpret_cast<void*>(&set_ipopt_clock), &self)) return false;
  return resolved.dli_fbase == self.dli_fbase;
}

}  // namespace rumex::nlp

namespace Ipopt {

double CpuTime() {
  using rumex::nlp::IpoptClock;
  if (rumex::nlp::ipopt_clock() == IpoptClock::kWallclock) return rumex::nlp::monotonic_seconds();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return rumex::nlp::seconds(usage.ru_utime);
}

double SysTime() {
  using rumex::nlp::IpoptClock;
  if (rumex::nlp::ipopt_clock() == IpoptClock::kWallclock) return 0.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return rumex::nlp::seconds(usage.ru_stime);
}

double WallclockTime() { return rumex::nlp::monotonic_seconds(); }

}  // namespace Ipopt
