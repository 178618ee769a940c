#pragma once
// Warehouse layouts: a rectangle of shelf blocks (obstacles) separated by aisles,
// with a free margin around them. In POGEMA toolbox terms: shelf_length =
// wall_width, shelf_depth = wall_height, blocks_per_row = walls_in_row, block_rows =
// walls_rows, margin_x = bottom_gap, aisle_x = horizontal_gap, aisle_y = vertical_gap
// (POGEMA uses vertical_gap for margin_y too).
#include <string>

#include "lagat/mapf/grid.hpp"

namespace lagat::gen {

struct WarehouseParams {
  int shelf_length = 9;    // cells of a shelf block along x
  int shelf_depth = 2;     // cells of a shelf block along y
  int blocks_per_row = 2;  // shelf blocks side by side
  int block_rows = 5;      // rows of shelf blocks
  int aisle_x = 1;         // free columns between blocks of a row
  int aisle_y = 1;         // free rows between block rows
  int margin_x = 2;        // free columns left and right of the blocks
  int margin_y = 1;        // free rows above and below the blocks
};

// Width 2*margin_x + blocks_per_row*shelf_length + (blocks_per_row-1)*aisle_x; height
// 2*margin_y + block_rows*shelf_depth + (block_rows-1)*aisle_y. Throws lagat::Error on
// non-positive block sizes/counts or negative gaps.
Grid generate_warehouse(const WarehouseParams& p, const std::string& name = "");

}  // namespace lagat::gen
