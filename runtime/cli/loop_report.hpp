// The parts of a closed loop's report that `rumex run` writes alike for a
// drive of a known field and for a live one (--known-fraction): what the
// loop recovered from, and where its time went.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rumex/mission/throughput.hpp"
#include "rumex/sim/closed_loop.hpp"

namespace rumex::cli {

// metrics.json's "trouble": every kind of recovery, counted.
nlohmann::ordered_json trouble_json(const sim::TroubleCounts& trouble);

// The summary's "recovered" line, newline-ended; empty when there was
// nothing to recover from.
std::string recovered_line(const sim::TroubleCounts& trouble);

// metrics.json's "time": per follower phase, the crawl, and weeds per hour.
// With the floor (the least time the drive's segments could take) where it
// is known: a live drive's segments change as it goes, so it has none.
nlohmann::ordered_json time_json(const mission::Throughput& time, bool with_floor);

// The summary's "time" line, newline-ended, with or without the floor.
std::string time_line(const mission::Throughput& time, bool with_floor);

}  // namespace rumex::cli
