// Work split over the two cores of the target machine, items interleaved so
// that both halves cost about the same; or kept on the calling thread while
// a OneCore guard lives on it (PlanOptions::threads = 1: a search beside the
// controller, which has the other core).
#pragma once

#include <functional>
#include <thread>

namespace rumex::dtsp::detail {

// The calling thread's share of the cores: a thread-local flag rather than a
// parameter through every helper the planners call (the neighbour lists,
// the Euclidean tour, the Dubins costs), all of which run on the planner's
// own thread.
inline thread_local bool one_core_only = false;

// While it lives, on_two_cores on this thread runs its work here, alone.
class OneCore {
 public:
  explicit OneCore(bool active) : previous_(one_core_only) { one_core_only = previous_ || active; }
  ~OneCore() { one_core_only = previous_; }
  OneCore(const OneCore&) = delete;
  OneCore& operator=(const OneCore&) = delete;

 private:
  bool previous_;
};

// Calls work(0, 2) here and work(1, 2) on a second thread: work(first,
// stride) handles items first, first + stride, ... Returns when both are
// done. Under a OneCore guard: work(0, 1) here.
template <class Work>
void on_two_cores(Work&& work) {
  if (one_core_only) {
    work(0, 1);
    return;
  }
  std::thread other([&] { work(1, 2); });
  work(0, 2);
  other.join();
}

// Inside on_two_cores' work(first, stride): calls `pause` (if set) on the
// calling thread's share only (first == 0; under a OneCore guard, all of
// the work), where a caller that shares the machine may hold it
// (PlanOptions::pause_point).
inline void pause_on_caller(const std::function<void()>& pause, int first) {
  if (pause && first == 0) pause();
}

}  // namespace rumex::dtsp::detail
