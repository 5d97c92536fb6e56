// Which weeds a plan visits, which it refuses or skips, and why, in the
// words of the messages and plan.json.
#include "reachable_weeds.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "rumex/dtsp/free_space_lengths.hpp"
#include "rumex/mission/plan.hpp"
#include "rumex/mission/reachability.hpp"

namespace rumex::cli {
namespace {

std::string reason(mission::Unreachable why, double turning_radius_m, double robot_radius_m) {
  switch (why) {
    case mission::Unreachable::kNoRoom:
      return fmt::format("no room for the robot's radius {} m plus the plan's margin {} m", robot_radius_m,
                         mission::kPlanMargin_m);
    case mission::Unreachable::kNoPath:
      return fmt::format("no forward path with turning radius {} m goes there and back out", turning_radius_m);
    case mission::Unreachable::kSearchGaveUp:
      return fmt::format("no forward path with turning radius {} m there and back out was found (the detour search "
                         "gave up)",
                         turning_radius_m);
  }
  return "unknown";
}

// Removes from `loaded` the weeds listed in `skipped` (input indices, sorted).
void remove(const std::vector<SkippedWeed>& skipped, io::LoadedField& loaded, std::vector<int>& input_index) {
  std::vector<dtsp::Weed> weeds;
  std::vector<std::string> where;
  std::vector<int> index;
  std::size_t next = 0;
  for (std::size_t k = 0; k < loaded.field.weeds.size(); ++k) {
    const auto input = static_cast<std::size_t>(input_index[k]);
    while (next < skipped.size() && skipped[next].weed < input) ++next;
    if (next < skipped.size() && skipped[next].weed == input) continue;
    weeds.push_back(loaded.field.weeds[k]);
    where.push_back(loaded.weed_where[k]);
    index.push_back(input_index[k]);
  }
  loaded.field.weeds = std::move(weeds);
  loaded.weed_where = std::move(where);
  input_index = std::move(index);
}

}  // namespace

ChosenWeeds every_weed(const io::LoadedField& loaded) {
  ChosenWeeds chosen{loaded.field.weeds, loaded.weed_where, {}, {}};
  for (std::size_t i = 0; i < loaded.field.weeds.size(); ++i) chosen.input_index.push_back(static_cast<int>(i));
  return chosen;
}

ChosenWeeds choose_reachable_weeds(io::LoadedField& loaded, const PlannerArgs& args, double robot_radius_m) {
  ChosenWeeds chosen = every_weed(loaded);
  // First the weeds the robot cannot stand on: the reachability check needs
  // every weed it looks at inside the fence.
  if (!args.skip_unreachable) io::check_weeds_clear_of_obstacles(loaded, robot_radius_m);
  std::vector<SkippedWeed> standing;
  for (const io::StandingProblem& p : io::standing_problems(loaded, robot_radius_m))
    standing.push_back({p.weed, io::describe(p, loaded, robot_radius_m)});
  remove(standing, loaded, chosen.input_index);

  std::vector<SkippedWeed> unreachable;
  for (const mission::UnreachableWeed& u :
       mission::unreachable_weeds(loaded.field, args.radius_m, robot_radius_m, args.headings,
                                  dtsp::FreeSpaceLengths::planning_limits()))
    unreachable.push_back({static_cast<std::size_t>(chosen.input_index[u.weed]),
                           reason(u.why, args.radius_m, robot_radius_m)});
  remove(unreachable, loaded, chosen.input_index);
  chosen.skipped = standing;
  chosen.skipped.insert(chosen.skipped.end(), unreachable.begin(), unreachable.end());
  std::sort(chosen.skipped.begin(), chosen.skipped.end(), [](const auto& a, const auto& b) { return a.weed < b.weed; });
  if (!unreachable.empty() && !args.skip_unreachable)
    throw io::InputError(fmt::format("{}: {}: the robot cannot visit {} (--skip-unreachable plans the rest)",
                                     loaded.file, skipped_list(chosen), unreachable.size() == 1 ? "it" : "them"));
  if (loaded.field.weeds.size() < 2)
    throw io::InputError(fmt::format("{}: {} of {} weeds left after skipping {}: a tour needs at least 2", loaded.file,
                                     loaded.field.weeds.size(), chosen.input_weeds.size(), skipped_list(chosen)));
  return chosen;
}

std::string skipped_list(const ChosenWeeds& chosen) {
  std::vector<std::string> reasons;
  std::vector<std::vector<std::size_t>> weeds;
  for (const SkippedWeed& s : chosen.skipped) {
    const auto at = std::find(reasons.begin(), reasons.end(), s.reason);
    if (at == reasons.end()) {
      reasons.push_back(s.reason);
      weeds.push_back({s.weed});
    } else {
      weeds[static_cast<std::size_t>(at - reasons.begin())].push_back(s.weed);
    }
  }
  std::string text;
  for (std::size_t k = 0; k < reasons.size(); ++k)
    text += fmt::format("{}{}: {}", k == 0 ? "" : "; ", io::weed_list(chosen.input_where, weeds[k]), reasons[k]);
  return text;
}

}  // namespace rumex::cli
