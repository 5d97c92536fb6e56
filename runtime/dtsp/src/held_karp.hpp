// The Held-Karp bound's two ascents, for tests that compare them
// (held_karp_bound picks one by the field's size).
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp::detail {

// kAllEdges: every 1-tree of the ascent is exact, O(n^2) a step.
// kCandidateEdges: the ascent's 1-trees use candidate edges, O(n log n) a
// step, with an exact 1-tree every few steps and at the end (the bound).
enum class Ascent { kAllEdges, kCandidateEdges };

// Weeds checked, n >= 3, tour_length_m a positive length.
double held_karp_ascent(const std::vector<Weed>& weeds, int iterations, double tour_length_m,
                        std::optional<std::chrono::steady_clock::time_point> deadline, Ascent ascent);

}  // namespace rumex::dtsp::detail
