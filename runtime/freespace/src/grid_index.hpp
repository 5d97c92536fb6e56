// A uniform grid over shapes, built once: each cell lists the shapes that may
// come within the robot radius of it, so a query looks at its cells only.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "planar.hpp"

namespace rumex::freespace {

class GridIndex {
 public:
  // `touches(item, cell)` says whether item may matter for a query inside
  // `cell` (a conservative test; it refines an item's box, so that a long
  // diagonal fence edge is listed in the cells along it, not in its whole
  // box). Boxes must already be grown by the robot radius. cell_size_m > 0,
  // or 0 for twice as many cells as items over their joint box.
  GridIndex(const std::vector<Box>& item_boxes, double cell_size_m,
            const std::function<bool(std::uint32_t item, const Box& cell)>& touches);
  GridIndex() = default;

  // Appends to `out` every item listed in a cell that `query` overlaps, each
  // once, in increasing order.
  void candidates(const Box& query, std::vector<std::uint32_t>& out) const;

  double cell_size_m() const { return cell_m_; }

 private:
  struct CellRange {
    int i0, j0, i1, j1;  // inclusive
  };
  bool cells_of(const Box& box, CellRange& range) const;

  double x0_ = 0.0, y0_ = 0.0, cell_m_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_begin_;  // [nx*ny + 1] into items_
  std::vector<std::uint32_t> items_;
};

}  // namespace rumex::freespace
