// Exact re-optimization of short stretches of the tour: for every stretch of
// `window` consecutive weeds, the best order of those weeds and their
// headings, between the fixed poses before and after the stretch. Depth-first
// over the orders with the heading DP carried along, pruned by the best
// stretch so far. This is what finds the loops through a patch of weeds
// closer than 2 rho, which moves of one weed or one edge at a time miss.
#pragma once

#include "dubins_costs.hpp"
#include "tour.hpp"

namespace rumex::dtsp::detail {

// One sweep over the stretches (those not containing an open path's anchor,
// and, for a closed tour, not across the end of the order vector). Applies
// each improvement when found; true if any.
bool reorder_windows(const DubinsCosts& c, Tour& t, int window);

}  // namespace rumex::dtsp::detail
