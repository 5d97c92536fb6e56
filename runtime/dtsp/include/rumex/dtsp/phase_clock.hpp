// Where a plan's wall time goes: seconds per phase, in the order the phases
// ran (the breakdown `rumex plan` writes into plan.json and prints).
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace rumex::dtsp {

struct PhaseSeconds {
  std::string name;
  double seconds = 0.0;
};

class PhaseClock {
 public:
  using Clock = std::chrono::steady_clock;
  PhaseClock() : last_(Clock::now()) {}

  // Ends the phase that ran since the last end (or since construction),
  // under `name`.
  void end(std::string name) {
    const Clock::time_point now = Clock::now();
    phases_.push_back({std::move(name), std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }
  // Ends the phase that ran since the last end as the phases a call timed
  // itself (`inner`, in order), and whatever of it they do not account for
  // under `rest` if that is a measurable part.
  void end_as(const std::vector<PhaseSeconds>& inner, const std::string& rest) {
    const Clock::time_point now = Clock::now();
    double accounted = 0.0;
    for (const PhaseSeconds& p : inner) accounted += p.seconds;
    phases_.insert(phases_.end(), inner.begin(), inner.end());
    const double left = std::chrono::duration<double>(now - last_).count() - accounted;
    if (left > 1e-3) phases_.push_back({rest, left});
    last_ = now;
  }
  const std::vector<PhaseSeconds>& phases() const { return phases_; }

 private:
  Clock::time_point last_;
  std::vector<PhaseSeconds> phases_;
};

}  // namespace rumex::dtsp
