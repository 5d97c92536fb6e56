// A lower bound that knows about turning: no closed tour (or open path)
// through the weeds at the given candidate headings is shorter.
//
// The Held-Karp bound is Euclidean: on dense or clustered fields, where most
// of a plan's length is turning, it says little (plans are 1.5-2.5 x it).
// This one prices what every tour must do at every weed: arrive at some
// heading and leave at the same one. Proof sketch (README, "Lower bounds"):
//
//   A tour T is a cycle of edges e = (a, h_a) -> (b, h_b) of Dubins length
//   D(e). Give every pair of weeds {a, b} a share s_ab (any real number) and
//   split L(T) = sum_e s(e) + sum_e [D(e) - s(e)].
//   Tree side: T is a 1-tree of the weeds, so for any degree penalties pi the
//   first sum is at least the cheapest 1-tree under s_ab + pi_a + pi_b, less
//   2 sum(pi) (Held and Karp's argument, with s for the straight line).
//   Charge side: add to each edge a penalty lambda of its tail weed, mu of
//   its head weed, and u(b, h_b) - u(a, h_a) for potentials u per (weed,
//   heading): the second sum grows by exactly sum(lambda) + sum(mu), for each
//   weed is a tail once and a head once and each visited node's potential
//   comes in once and goes out once. Charge half of each priced edge to each
//   of its ends: weed i, visited at heading h, holds half its in-edge and half
//   its out-edge, so at least half the cheapest priced edge into (i, h) plus
//   half the cheapest out of it, from or to any other weed at any of its
//   headings. Hence for every s, pi, lambda, mu and u
//     L(T) >= 1-tree(s + pi) - 2 sum(pi)
//             + sum_i min_h [in_i(h) + out_i(h)] / 2 - sum(lambda + mu),
//   whatever order and headings T takes. Subgradient ascent chooses them
//   (each weed the cheapest neighbour of exactly one other each way, each
//   share toward the side that uses its pair); no choice can make it wrong.
//   Pairs beyond each weed's nearest candidates keep the share theta0 E
//   (E the straight line, theta0 <= 1), so their remainder is at least
//   (1 - theta0) times the distance to the nearest weed not among them.
//   Open paths: a closed tour through two more nodes, the start and the end,
//   joined by an edge of no length; the same argument with the start a tail
//   and the end a head of their own in the charges, and in the tree side
//   the start's edges and the end's at theta0 E (0 to an end with no pose).
//   Beyond kSplitUpTo weeds (2000) one theta for every share (s = theta E),
//   the tree side theta times the Held-Karp bound (closed) or the minimum
//   spanning tree of the weeds and the ends (open).
//
// The bound holds for tours whose headings are among `headings_rad` at
// every weed: a planner's K candidates. A tour free to take any heading can
// be shorter than it (refine_headings's plans can); the Held-Karp bound
// holds for those too.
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
  // The Held-Karp bound of these weeds, if known (closed tours; computed
  // here if unset): the result is never below it. Open paths use the
  // minimum spanning tree of the weeds and the path's ends instead.
  std::optional<double> held_karp_m;
  // A tour's length, if known (e.g. the plan's), to aim the ascent's steps
  // at; unset: twice the Euclidean part. It changes how fast the bound
  // rises, never whether it is one.
  std::optional<double> tour_length_m;
  int iterations = 400;  // steps per ascent (the split: two ascents; one theta: five)
  // Each weed's candidates: its `candidates` nearest, and more (up to 40)
  // while they lie within `candidate_radii` turning radii; edges to the
  // weeds beyond are priced by the straight line (see above). More
  // candidates, a tighter bound, more lengths: on dense fields (ten weeds
  // per square turning radius) the bound needs those within 3 rho.
  int candidates = 16;
  double candidate_radii = 3.0;
  // The ascent stops here if given (after its first step): a weaker bound,
  // never an invalid one; so do the lengths before it (see `charged`).
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

struct TurningBound {
  double length_m = 0.0;  // no tour at those headings is shorter
  double theta = 0.0;     // the theta of the ascent that gave it (the split's: 1)
  int steps = 0;          // ascent steps taken over all thetas
  // False: the deadline came before the charges' lengths were computed
  // (about n x 20-40 x K^2 Dubins paths: 10 000 weeds at K = 10 take some
  // 10 s on two cores), and length_m is only held_karp_m (0 if not given,
  // and for open paths).
  bool charged = false;
};

// Throws std::invalid_argument as plan_coupled for a bad field or radius, and
// for no headings or a non-finite one.
TurningBound turning_bound(const std::vector<Weed>& weeds, const TurningBoundOptions& options);

// K headings k 2 pi / K, k = 0 .. K-1: the coupled planner's candidates.
std::vector<double> candidate_headings(int k);

}  // namespace rumex::dtsp
