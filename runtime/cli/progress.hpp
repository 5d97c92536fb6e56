// Progress of long work on stderr, rewritten in place; silent when stderr is
// not a terminal or with --quiet, so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace rumex::cli {

class Progress {
 public:
  Progress(std::ostream& err, bool quiet);
  // Shows `line` unless the last one is less than 0.2 s old (or force).
  void show(const std::string& line, bool force = false);
  // Ends the progress line (if one is showing).
  void done();

 private:
  std::ostream& err_;
  bool enabled_;
  bool showing_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace rumex::cli
