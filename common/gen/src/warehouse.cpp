#include "lagat/gen/warehouse.hpp"

#include "lagat/util/error.hpp"

namespace lagat::gen {

Grid generate_warehouse(const WarehouseParams& p, const std::string& name) {
  if (p.shelf_length < 1 || p.shelf_depth < 1 || p.blocks_per_row < 1 || p.block_rows < 1)
    throw Error("warehouse: shelf length/depth and block counts must be at least 1");
  if (p.aisle_x < 0 || p.aisle_y < 0 || p.margin_x < 0 || p.margin_y < 0)
    throw Error("warehouse: aisles and margins must be non-negative");
  const int width =
      2 * p.margin_x + p.blocks_per_row * p.shelf_length + (p.blocks_per_row - 1) * p.aisle_x;
  const int height = 2 * p.margin_y + p.block_rows * p.shelf_depth + (p.block_rows - 1) * p.aisle_y;
  if (static_cast<long long>(width) * height > 100000000LL) throw Error("warehouse: map too large");
  std::vector<bool> free_cells(static_cast<size_t>(width) * height, true);
  for (int r = 0; r < p.block_rows; ++r) {
    const int y0 = p.margin_y + r * (p.shelf_depth + p.aisle_y);
    for (int b = 0; b < p.blocks_per_row; ++b) {
      const int x0 = p.margin_x + b * (p.shelf_length + p.aisle_x);
      for (int y = y0; y < y0 + p.shelf_depth; ++y)
        for (int x = x0; x < x0 + p.shelf_length; ++x)
          free_cells[static_cast<size_t>(y) * width + x] = false;
    }
  }
  return Grid(width, height, free_cells, name);
}

}  // namespace lagat::gen
