#pragma once
// A 4-connected grid map. Free cells get dense vertex ids 0..V-1 in row-major
// order (as lacam3 numbers them); cell index = y * width + x, origin top-left.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lagat {

using VertexId = int32_t;
constexpr VertexId kNoVertex = -1;

struct Cell {
  int x = 0;  // column
  int y = 0;  // row
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

class Grid {
 public:
  Grid() = default;
  // rows[y][x]: true = free. All rows must have the same width.
  Grid(int width, int height, const std::vector<bool>& free_cells, std::string name = "");

  int width() const { return width_; }
  int height() const { return height_; }
  int num_vertices() const { return static_cast<int>(cell_of_.size()); }
  int num_cells() const { return width_ * height_; }
  const std::string& name() const { return name_; }  // file name the grid came from

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool is_free(int x, int y) const {
    return in_bounds(x, y) && id_of_[y * width_ + x] != kNoVertex;
  }
  // kNoVertex for blocked or out-of-bounds cells.
  VertexId vertex(int x, int y) const {
    return in_bounds(x, y) ? id_of_[y * width_ + x] : kNoVertex;
  }
  VertexId vertex(const Cell& c) const { return vertex(c.x, c.y); }
  Cell cell(VertexId v) const { return cell_of_[v]; }
  int x(VertexId v) const { return cell_of_[v].x; }
  int y(VertexId v) const { return cell_of_[v].y; }

  // Free 4-neighbours of v, in the fixed order up (y-1), down (y+1), left, right.
  const std::vector<VertexId>& neighbors(VertexId v) const { return neighbors_[v]; }
  bool adjacent(VertexId u, VertexId v) const;
  int manhattan(VertexId u, VertexId v) const;

  // 4-connected component label of each vertex (labels 0..k-1).
  const std::vector<int>& components() const { return component_; }
  int num_components() const { return num_components_; }
  double obstacle_ratio() const;
  // Share of free cells with at most two free neighbours (corridors, dead ends,
  // corners): 0.73 on the paper's dense-maze, 0.07 on random-32-32-10.
  double corridor_share() const;

  // The map as '.'/'@' rows (MovingAI body without header).
  std::vector<std::string> rows() const;

 private:
  int width_ = 0, height_ = 0;
  std::string name_;
  std::vector<VertexId> id_of_;  // cell index -> vertex id or kNoVertex
  std::vector<Cell> cell_of_;    // vertex id -> cell
  std::vector<std::vector<VertexId>> neighbors_;
  std::vector<int> component_;
  int num_components_ = 0;
};

// MovingAI .map ('type octile', 'height H', 'width W', 'map', H rows; '.', 'G', 'S'
// free; '@', 'O', 'T', 'W' blocked) or a POGEMA text map (rows of '.'/'#' only),
// told apart by the first line. Throws ParseError (file, line) on malformed input.
Grid load_grid(const std::string& path);
Grid parse_movingai_map(const std::string& text, const std::string& name);
Grid parse_pogema_map(const std::string& text, const std::string& name);
// MovingAI text of a grid (type octile header, '.' free, '@' blocked).
std::string to_movingai_map(const Grid& g);
// Identity of a grid's cells, independent of its name or file: "WxH-" and 16 hex
// digits of FNV-1a 64 over the blocked/free cells, row-major (model.json records
// the map a model was fine-tuned on this way; solve matches it).
std::string map_fingerprint(const Grid& g);

}  // namespace lagat
