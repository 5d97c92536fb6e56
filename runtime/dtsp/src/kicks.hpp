// The coupled search's perturbation: double-bridge kicks of a tour, each
// searched only where it cut, kept when the tour got shorter.
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "dubins_costs.hpp"
#include "tour.hpp"

namespace rumex::dtsp::detail {

// Cuts the tour in four (after position 0, which an open path's anchor
// keeps) and reconnects them A C B D. Returns the weeds at the ends of the
// three new edges; none for a tiny tour (under 8 weeds: two weeds swapped
// instead) or a kick that did nothing.
std::vector<int> double_bridge(Tour& t, std::mt19937_64& rng);

// Kicks `best` until `in_a_row` kicks in a row found nothing shorter or
// `before_kick()` says stop (it is asked before every kick; the caller's
// clock and progress live there). A kick is searched only around its cuts
// (local_search_around); a tiny tour's swap, or a kick that did nothing,
// gets the local search of the whole tour, stopped by `time_left`. Returns
// true if `best` got shorter.
bool kick_until_stuck(const DubinsCosts& c, const std::vector<std::vector<int>>& near, LengthedTour& best,
                      long in_a_row, std::mt19937_64& rng, const std::function<bool()>& before_kick,
                      const std::function<bool()>& time_left);

}  // namespace rumex::dtsp::detail
