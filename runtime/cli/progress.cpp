#include "progress.hpp"

#include <unistd.h>

#include <iostream>

namespace rumex::cli {

Progress::Progress(std::ostream& err, bool quiet)
    : err_(err), enabled_(!quiet && &err == &std::cerr && isatty(STDERR_FILENO)) {}

void Progress::show(const std::string& line, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && showing_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  err_ << "\r\033[K" << line << std::flush;
  showing_ = true;
}

void Progress::done() {
  if (enabled_ && showing_) err_ << "\r\033[K" << std::flush;
  showing_ = false;
}

}  // namespace rumex::cli
