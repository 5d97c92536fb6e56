// Building the grid (two passes: count per cell, then fill) and the
// candidates of a query box.
#include "grid_index.hpp"

#include <algorithm>
#include <cmath>

namespace rumex::freespace {
namespace {

// Cells per axis at most: bounds the grid's memory for far-flung fields.
constexpr int kMaxCellsPerAxis = 1024;

}  // namespace

GridIndex::GridIndex(const std::vector<Box>& item_boxes, double cell_size_m,
                     const std::function<bool(std::uint32_t, const Box&)>& touches) {
  if (item_boxes.empty()) return;
  Box bounds = item_boxes.front();
  for (const Box& b : item_boxes) bounds = bounds.joined(b);
  const double width = std::max(bounds.x_max - bounds.x_min, 1e-6);
  const double height = std::max(bounds.y_max - bounds.y_min, 1e-6);
  const double items = static_cast<double>(item_boxes.size());
  cell_m_ = cell_size_m > 0.0 ? cell_size_m : std::sqrt(width * height / (2.0 * items));
  cell_m_ = std::max({cell_m_, width / kMaxCellsPerAxis, height / kMaxCellsPerAxis});
  x0_ = bounds.x_min;
  y0_ = bounds.y_min;
  nx_ = std::clamp(static_cast<int>(std::ceil(width / cell_m_)), 1, kMaxCellsPerAxis);
  ny_ = std::clamp(static_cast<int>(std::ceil(height / cell_m_)), 1, kMaxCellsPerAxis);

  const auto for_each_cell = [&](std::uint32_t item, auto&& visit) {
    CellRange r{};
    if (!cells_of(item_boxes[item], r)) return;
    for (int j = r.j0; j <= r.j1; ++j) {
      for (int i = r.i0; i <= r.i1; ++i) {
        const Box cell{x0_ + i * cell_m_, y0_ + j * cell_m_, x0_ + (i + 1) * cell_m_, y0_ + (j + 1) * cell_m_};
        if (touches(item, cell)) visit(static_cast<std::size_t>(j) * nx_ + i);
      }
    }
  };
  const auto n_items = static_cast<std::uint32_t>(item_boxes.size());
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::uint32_t item = 0; item < n_items; ++item) for_each_cell(item, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  cell_begin_ = count;
  items_.resize(cell_begin_.back());
  // Filled in item order, so each cell's list is sorted.
  for (std::uint32_t item = 0; item < n_items; ++item)
    for_each_cell(item, [&](std::size_t c) { items_[count[c]++] = item; });
}

bool GridIndex::cells_of(const Box& box, CellRange& range) const {
  if (nx_ == 0) return false;
  const auto cell = [&](double v, double origin, int n) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / cell_m_), 0.0, static_cast<double>(n - 1)));
  };
  if (box.x_max < x0_ || box.y_max < y0_ || box.x_min > x0_ + nx_ * cell_m_ || box.y_min > y0_ + ny_ * cell_m_)
    return false;
  range = {cell(box.x_min, x0_, nx_), cell(box.y_min, y0_, ny_), cell(box.x_max, x0_, nx_), cell(box.y_max, y0_, ny_)};
  return true;
}

void GridIndex::candidates(const Box& query, std::vector<std::uint32_t>& out) const {
  CellRange r{};
  if (!cells_of(query, r)) return;
  const std::size_t first = out.size();
  for (int j = r.j0; j <= r.j1; ++j) {
    for (int i = r.i0; i <= r.i1; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
      out.insert(out.end(), items_.begin() + cell_begin_[c], items_.begin() + cell_begin_[c + 1]);
    }
  }
  // One cell's list is sorted already; several overlap, so merge them.
  if (r.i0 != r.i1 || r.j0 != r.j1) {
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
  }
}

}  // namespace rumex::freespace
