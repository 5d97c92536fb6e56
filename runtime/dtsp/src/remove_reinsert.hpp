// The large-neighbourhood phase of the coupled search: take out a few weeds
// that lie close together, put each back where it adds least (with its best
// heading there), re-choose the headings around the places that changed, and
// keep the result unless the tour got longer by more than a falling threshold. A round costs O(removed) length
// look-ups plus O(n) bookkeeping, not a sweep over the whole tour, so that a
// field of thousands of weeds gets hundreds of thousands of rounds.
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "dubins_costs.hpp"
#include "tour.hpp"

namespace rumex::dtsp::detail {

struct RemovalSettings {
  int rounds = 0;
  int most_removed = 8;  // weeds taken out per round: 1 ... most_removed
  // How much longer a round may make the tour at first, in mean edge
  // lengths; falls linearly to zero over the rounds.
  double start_threshold_edges = 0.0;
  // Called before every round with the tour's length; false stops the phase.
  std::function<bool(double length_m)> keep_going;
};

// Returns the tour's length afterwards (recomputed, not accumulated).
double remove_and_reinsert(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                           const RemovalSettings& settings, std::mt19937_64& rng);

}  // namespace rumex::dtsp::detail
