// The tree side of the turning bound's split for closed tours
// (rumex/dtsp/turning_bound.hpp).
#pragma once

#include <vector>

#include "turning_charges.hpp"

namespace rumex::dtsp::detail {

// Instead of one theta for every edge, each candidate pair {i, j} carries
// its own share s_ij of the edge on the tree's side (every heading pair
// between them: the tree knows no headings), the rest D - s_ij on the
// charges' side; pairs that are no candidates keep theta0 E. Any shares give
// a bound (a tour is a 1-tree, and the charges bound the rest of any tour);
// the ascent moves each share toward where it is used: up where the tree
// takes the pair and the charges do not, down where the charges do.
struct Pairs {
  std::vector<int> id;          // [slots]: the pair of the slot's two weeds (the same from both ends)
  std::vector<double> line_m;   // [pairs]
  int count = 0;
};

// The pairs of the slots, each numbered once.
Pairs pairs_of(const Lengths& l);

// The cheapest 1-tree (weed 0 joined by its two cheapest edges to a minimum
// spanning tree of the others) under c1 + pi_i + pi_j, by Prim in O(n^2);
// its value less 2 sum(pi), each weed's degree, and which pairs it used.
double split_one_tree(const std::vector<Weed>& weeds, const Lengths& l, const Pairs& pairs,
                      const std::vector<double>& share, double theta0, const std::vector<double>& pi,
                      std::vector<int>& degree, std::vector<char>& pair_used);

// The same for an open path, seen as a closed tour through two more nodes:
// the start (node n) and the end, joined by an edge of no length. Its
// 1-tree: a minimum spanning tree of the weeds and the start (edges to the
// start theta0 E), the start's edge to the end, and the end's cheapest edge
// from a weed (theta0 E to the end pose; 0 without one). pi and degree have
// n + 1 entries, the start's last (the end's penalty is 0, its degree 2).
double split_open_tree(const std::vector<Weed>& weeds, const Lengths& l, const Pairs& pairs,
                       const std::vector<double>& share, double theta0, const std::vector<double>& pi,
                       const OpenEnds& ends, std::vector<int>& degree, std::vector<char>& pair_used);

}  // namespace rumex::dtsp::detail
