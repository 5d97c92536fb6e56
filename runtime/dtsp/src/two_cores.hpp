// Work split over the two cores of the target machine, items interleaved so
// that both halves cost about the same.
#pragma once

#include <thread>

namespace rumex::dtsp::detail {

// Calls work(0, 2) here and work(1, 2) on a second thread: work(first,
// stride) handles items first, first + stride, ... Returns when both are done.
template <class Work>
void on_two_cores(Work&& work) {
  std::thread other([&] { work(1, 2); });
  work(0, 2);
  other.join();
}

}  // namespace rumex::dtsp::detail
