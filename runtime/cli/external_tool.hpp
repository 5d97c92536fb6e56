// Running a helper program (rsvg-convert) that rumex does not trust to end:
// it is killed, with every process it started, when it takes too long.
#pragma once

#include <string>
#include <vector>

namespace rumex::cli {

enum class ToolOutcome { kSucceeded, kFailed, kTimedOut };

// True if `program` is an executable file in a folder of $PATH.
bool on_path(const std::string& program);

// Runs argv[0] (looked up on $PATH) with the arguments argv[1..] in a process
// group of its own and waits at most timeout_s seconds of wall time; then the
// whole group is killed (SIGKILL) and reaped. If rumex itself dies first,
// the tool is killed too (PR_SET_PDEATHSIG). kFailed: it could not start or
// exited non-zero or by a signal.
ToolOutcome run_with_timeout(const std::vector<std::string>& argv, double timeout_s);

}  // namespace rumex::cli
