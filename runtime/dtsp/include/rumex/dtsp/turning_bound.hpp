// A lower bound that knows about turning: no closed tour (or open path)
// through the weeds at the given candidate headings is shorter.
//
// The Held-Karp bound is Euclidean: on dense or clustered fields, where most
// of a plan's length is turning, it says little (plans are 1.5-2.5 x it).
// This one prices what every tour must do at every weed: arrive along some
// heading and leave along the same one. Proof sketch (README, "Lower bounds"):
//
//   A tour T is a cycle of edges e = (a, h_a) -> (b, h_b) with Dubins length
//   D(e) >= E(e), the straight line. For theta in [0, 1], split
//   L(T) = theta sum_e E(e) + sum_e c(e), c(e) = D(e) - theta E(e) >= 0.
//   The first sum is at least theta H, H the Held-Karp bound (or, for an open
//   path, the minimum spanning tree of its weeds and ends). In the second, add
//   to each edge a penalty lambda of its tail's weed and mu of its head's: the
//   sum grows by exactly sum(lambda) + sum(mu), for each weed is a tail once
//   and a head once. Charge half of each edge's priced cost to each end:
//   every weed i, visited at heading h, holds half its in-edge and half its
//   out-edge, at least half the cheapest edge into (i, h) plus half the
//   cheapest edge out of (i, h) from or to any other weed at any heading. So
//     L(T) >= theta H + sum_i min_h [in_i(h) + out_i(h)] / 2 - sum(lambda + mu)
//   for every theta and every penalty: no tour is shorter, whatever order
//   and headings it takes. The penalties are chosen by subgradient ascent
//   (each weed should be the cheapest predecessor and successor of exactly
//   one other) and theta from a few values; neither choice can make it wrong.
//   Edges to weeds beyond each weed's nearest candidates are priced by the
//   straight line to the nearest weed not among them, which they cannot
//   undercut.
//
// The bound holds for tours whose headings are among `headings_rad` at
// every weed: a planner's K candidates, or those with the refined headings
// added. A tour free to take any heading can be shorter than it (by the
// discretisation's share); the Held-Karp bound holds for those too.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "rumex/dtsp/planner.hpp"

namespace rumex::dtsp {

struct TurningBoundOptions {
  double turning_radius_m = 0.5;
  // The headings a tour may take at each weed (radians, any order, at least one).
  std::vector<double> headings_rad;
  // Unset: the closed tour. Set: the open path from start (to end if set).
  std::optional<OpenEnds> open;
  // The Euclidean part of the split: the Held-Karp bound of these weeds
  // (closed tours; computed here if unset). Open paths use the minimum
  // spanning tree of the weeds and the path's ends instead.
  std::optional<double> held_karp_m;
  // A tour's length, if known (e.g. the plan's), to aim the ascent's steps
  // at; unset: twice the Euclidean part. It changes how fast the bound
  // rises, never whether it is one.
  std::optional<double> tour_length_m;
  int iterations = 400;  // ascent steps per theta
  // Weeds beyond each weed's `candidates` nearest are priced by the
  // straight line (see above): more candidates, a tighter bound, more lengths.
  int candidates = 16;
  // The ascent stops here if given (after its first step): a weaker bound,
  // never an invalid one.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

struct TurningBound {
  double length_m = 0.0;  // no tour at those headings is shorter
  double theta = 0.0;     // the split that gave it (0: turning only)
  int steps = 0;          // ascent steps taken over all thetas
};

// Throws std::invalid_argument as plan_coupled for a bad field or radius, and
// for no headings or a non-finite one.
TurningBound turning_bound(const std::vector<Weed>& weeds, const TurningBoundOptions& options);

// K headings k 2 pi / K, k = 0 .. K-1: the coupled planner's candidates.
std::vector<double> candidate_headings(int k);

}  // namespace rumex::dtsp
