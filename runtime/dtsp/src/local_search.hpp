// The coupled search's local moves over order and headings, and the local
// search that applies them until none improves.
#pragma once

#include <functional>
#include <vector>

#include "dubins_costs.hpp"
#include "tour.hpp"

namespace rumex::dtsp::detail {

// Optimal headings for the tour's order (cycle DP, O(n K^3)).
void best_headings(const DubinsCosts& c, Tour& t);
// One sweep of single-weed moves next to a near weed; true if any applied.
bool relocate(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t);
// One sweep of 2-opt moves with the reversed stretch's headings turned by pi
// (K even only); true if any applied.
bool reverse_stretch(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t);
// The local search where a kick cut, and nowhere else (don't-look bits: the
// rest of the tour was a local optimum before the kick): headings re-chosen
// around the weeds `around`, relocation and 2-opt tried from them and from
// every weed an applied move touches, then the headings around every weed
// touched. A tenth of a full local search's cost or less at 150 weeds.
void local_search_around(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                         std::vector<int> around);
// Best headings for positions a..b (0 <= a <= b < n, b - a < n - 2, no
// wrap) with the headings before and after them fixed, by the path DP;
// returns the change of the tour's length (never > 0).
double rechoose_headings(const DubinsCosts& c, Tour& t, int a, int b);
// Both sweeps until neither improves, then the optimal headings, until those
// do not improve either.
// Stops between sweeps once keep_going() is false (if given): on dense fields
// of thousands of weeds one local search from the Euclidean tour takes
// longer than a whole time limit.
void local_search(const DubinsCosts& c, const std::vector<std::vector<int>>& near, Tour& t,
                  const std::function<bool()>& keep_going = {});

}  // namespace rumex::dtsp::detail
