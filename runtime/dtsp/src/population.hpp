// The coupled search's memetic phase: several local optima kept at once and
// recombined, where one tour's kicks stall in a funnel (issue 15's dense
// clustered fields: 30 000 kicks in a row do not leave it, while searches
// from other seeds end in shorter ones).
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "dubins_costs.hpp"
#include "tour.hpp"

namespace rumex::dtsp::detail {

// A child of two tours over the same weeds (and the same anchor, if any):
// a stretch of `first` as it stands (its order and headings), then every
// other weed in the order `second` visits them after the stretch's last
// weed, with `second`'s headings. An open path's anchor stays at position 0.
Tour order_crossover(const Tour& first, const Tour& second, std::mt19937_64& rng);

// The weeds at the ends of the child's edges that neither parent has (the
// same weeds and headings at both ends): where the crossover joined its
// pieces and where the second parent's order skips the stretch's weeds. The
// child's other edges are edges of local optima already, so its local
// search starts from these (local_search_around), as a kick's does from its
// cuts: at 150 weeds on the dense fields that gives a 20 s search some
// twice the children of a full local search each, and shorter plans
// (benchmarks/RESULTS.md).
std::vector<int> weeds_at_new_edges(const Tour& child, const Tour& first, const Tour& second, int headings);

struct PopulationSettings {
  int members;  // PlanOptions::population
  // Double bridges at once that set each new member off from the first,
  // before its local search and kicks.
  int bridges_apart;
  // Children in a row that leave the shortest member as it was end the
  // search (PlanOptions::generations).
  long generations_in_a_row;
};

// From `first` (a local optimum), `settings.members - 1` more members, each
// the first kicked apart, searched and given `improve`; then children of
// two members picked at random (order_crossover, the local search around
// its new edges, `improve`), each taking the place of the longest member when
// it is shorter and no member has its length already (so that the
// population does not fill with one tour). `keep_going()` is asked before
// every member and child, and `improve` is expected to ask the clock
// before each kick; a new member's local search of the whole tour stops
// between sweeps once `time_left()` is false, and a child's search around
// its new edges is a few kicks' worth, so neither runs far past the caller's
// reserve. Returns the shortest member: never longer than `first`.
LengthedTour evolve(const DubinsCosts& c, const std::vector<std::vector<int>>& near, LengthedTour first,
                    const PopulationSettings& settings, std::mt19937_64& rng,
                    const std::function<void(LengthedTour&)>& improve, const std::function<bool()>& keep_going,
                    const std::function<bool()>& time_left);

}  // namespace rumex::dtsp::detail
