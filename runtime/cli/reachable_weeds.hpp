// The weeds a plan can visit: those the robot can stand on and that a
// forward path with the plan's turning radius reaches and leaves again. The
// others are refused with one message, or left out (--skip-unreachable).
#pragma once

#include <string>
#include <vector>

#include "arguments.hpp"
#include "rumex/io/field_file.hpp"

namespace rumex::cli {

struct SkippedWeed {
  std::size_t weed = 0;  // index in the input field
  std::string reason;    // "outside the boundary", "no forward path with turning radius 0.55 m ..."
};

// The input's weeds, which of them are planned and which are left out.
struct ChosenWeeds {
  std::vector<dtsp::Weed> input_weeds;   // every weed, as read
  std::vector<std::string> input_where;  // input_where[i]: where input weed i is in the file
  std::vector<int> input_index;          // input_index[k]: the planned weed k's index in the input
  std::vector<SkippedWeed> skipped;      // in input order
};

// Every weed of `loaded`, none skipped (a tour read from tour.csv).
ChosenWeeds every_weed(const io::LoadedField& loaded);

// Leaves in `loaded` only the weeds the robot can visit and returns which
// they are. `loaded` as read with io::WeedsOutside::kKeep when skipping.
// Without args.skip_unreachable throws io::InputError naming the file, the
// weeds (index and where) and why, for the first weeds the robot cannot
// stand on (io::check_weeds_clear_of_obstacles), or else for every weed no
// path reaches (mission::unreachable_weeds). With it, leaves them out; throws
// io::InputError if fewer than 2 weeds remain.
ChosenWeeds choose_reachable_weeds(io::LoadedField& loaded, const PlannerArgs& args, double robot_radius_m);

// "weeds 3 (line 5), 7 (line 9): outside the boundary; weed 4 (line 6): ...":
// the weeds grouped by reason, in the order of their first weed.
std::string skipped_list(const ChosenWeeds& chosen);

}  // namespace rumex::cli
