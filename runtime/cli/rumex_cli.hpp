// The rumex command line. run_rumex is main() without the process, so tests
// can drive it; it returns the exit code and writes messages to out / err.
#pragma once

#include <ostream>

namespace rumex::cli {

int run_rumex(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace rumex::cli
