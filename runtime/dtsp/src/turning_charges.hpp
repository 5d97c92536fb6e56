// The charges of the turning bound (rumex/dtsp/turning_bound.hpp): each
// weed, at its best heading, holds half of the cheapest edge into it and
// half of the cheapest edge out of it, at those headings, with the edges'
// lengths less what the tree side of the split already counts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "rumex/dtsp/turning_bound.hpp"

namespace rumex::dtsp::detail {

// Each weed's candidate edges ("slots"): to its nearest weeds, and from
// every weed that has it among its own nearest, so that a pair is a
// candidate from both of its ends (the split below gives a pair one share,
// which both ends' charges must see). Per slot (i, j) and heading indices h
// of i and g of j: the Dubins lengths from (j, g) into (i, h) and out of
// (i, h) to (j, g). What the charges read at every step.
struct Lengths {
  int n = 0, k = 0;
  std::vector<int> first;      // [n + 1]: weed i's slots are first[i] .. first[i + 1] - 1
  std::vector<int> other;      // [slots]: the weed at the slot's far end
  std::vector<int> reverse;    // [slots]: the far end's slot back to this weed
  std::vector<double> line_m;  // [slots]: the straight line to it
  // [n]: no weed outside i's slots is nearer than this (inf if none is outside)
  std::vector<double> far_m;
  std::vector<float> into;    // [slots][k][k]
  std::vector<float> out_of;  // [slots][k][k]
  // Open paths: from the start into (i, h), out of (i, h) to the end (0 without one).
  std::vector<double> from_start, to_end;        // [n][k]
  std::vector<double> start_line_m, end_line_m;  // [n]
  int slots() const { return static_cast<int>(other.size()); }
  std::size_t at(int slot, int h) const { return (static_cast<std::size_t>(slot) * k + h) * k; }
  std::size_t node(int i, int h) const { return static_cast<std::size_t>(i) * k + h; }
};

// The slots and their lengths (on two cores), each length rounded down to a
// float: a stored length never exceeds the true one. Nothing when
// options.deadline comes first, or is seen to come first at the pace of the
// first weeds.
std::optional<Lengths> lengths_of(const std::vector<Weed>& weeds, const TurningBoundOptions& options);

// The penalties of the split (see the header): lambda on each edge's tail
// weed, mu on its head weed, and a potential u per (weed, heading) added at
// an edge's head and taken off at its tail, which a tour's sum never sees
// (each node it visits is a head once and a tail once) but which makes a
// weed's cheapest neighbours agree on the heading they use it at. Open paths
// add two ends that are not weeds: the start, a tail once (lambda[n]), and
// the end, a head once (mu[n]; without an end pose, the last weed's edge to
// nowhere, of length 0); their potentials are 0.
struct Penalties {
  std::vector<double> lambda, mu;  // [n (+1 open)]
  std::vector<double> u;           // [n][k]
};

// The bound at these penalties for one theta, and its subgradient.
struct Evaluation {
  double value = 0.0;
  Penalties slope;
  std::vector<double> picks;  // [slots]: halves of charges that took the slot's edge, either way
};

// The charges at these penalties, less sum(lambda + mu): what the edges'
// remainders add to the tree side's bound. `tree_share` [slots]: the part of
// each candidate edge the tree side already counts (theta E, or a pair's
// share); edges beyond the slots and to the open ends count theta E there.
Evaluation evaluate_charges(const Lengths& l, const std::vector<double>& tree_share, double theta, const Penalties& p,
                            bool open);

}  // namespace rumex::dtsp::detail
