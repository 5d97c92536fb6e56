// The coupled search's working tour: weeds in visiting order, one heading
// index per position, and the lengths every move needs.
#pragma once

#include <optional>
#include <vector>

#include "dubins_costs.hpp"

namespace rumex::dtsp::detail {

struct Tour {
  std::vector<int> order;    // weeds in visiting order
  std::vector<int> heading;  // heading index at each position
  // An open path's anchor (its start, an extra weed) at position 0; -1 for a
  // closed tour. Every move keeps position 0 where it is: relocation skips
  // it, 2-opt reverses stretches after it, the kicks cut after it.
  int anchor = -1;

  int size() const { return static_cast<int>(order.size()); }
  int next(int i) const { return i + 1 == size() ? 0 : i + 1; }
  int previous(int i) const { return i == 0 ? size() - 1 : i - 1; }
};

// A tour and its length, as a search keeps them.
struct LengthedTour {
  Tour tour;
  double length_m = 0.0;
};

// pos[weed] = its position in the tour, for the weeds in it; pos must have
// room for every weed index (weeds taken out keep stale entries).
inline void fill_positions(const Tour& t, std::vector<int>& pos) {
  for (int i = 0; i < t.size(); ++i) pos[t.order[i]] = i;
}

// The same, for a tour that holds every weed.
inline std::vector<int> positions(const Tour& t) {
  std::vector<int> pos(t.order.size());
  fill_positions(t, pos);
  return pos;
}

// From position i to the next one, with the headings the tour has there.
inline double edge(const DubinsCosts& c, const Tour& t, int i) {
  const int j = t.next(i);
  return c(t.order[i], t.heading[i], t.order[j], t.heading[j]);
}

inline double length(const DubinsCosts& c, const Tour& t) {
  double total = 0.0;
  for (int i = 0; i < t.size(); ++i) total += edge(c, t, i);
  return total;
}

// The plan a search's tour stands for: headings in radians, lengths
// recomputed from the poses; a closed tour rotated to start at weed 0, an
// open path without its anchor.
Plan to_plan(const std::vector<Weed>& weeds, const DubinsCosts& c, Tour t, double rho,
             const std::optional<OpenEnds>& open);

}  // namespace rumex::dtsp::detail
