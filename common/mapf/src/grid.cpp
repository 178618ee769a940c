#include "lagat/mapf/grid.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/hash.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

Grid::Grid(int width, int height, const std::vector<bool>& free_cells, std::string name)
    : width_(width), height_(height), name_(std::move(name)) {
  if (width <= 0 || height <= 0) throw Error("grid: width and height must be positive");
  if (static_cast<int>(free_cells.size()) != width * height)
    throw Error("grid: cell count does not match width x height");
  id_of_.assign(width * height, kNoVertex);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (free_cells[y * width + x]) {
        id_of_[y * width + x] = static_cast<VertexId>(cell_of_.size());
        cell_of_.push_back({x, y});
      }
  neighbors_.resize(cell_of_.size());
  static constexpr int kDx[4] = {0, 0, -1, 1};
  static constexpr int kDy[4] = {-1, 1, 0, 0};
  for (size_t v = 0; v < cell_of_.size(); ++v)
    for (int d = 0; d < 4; ++d) {
      const VertexId u = vertex(cell_of_[v].x + kDx[d], cell_of_[v].y + kDy[d]);
      if (u != kNoVertex) neighbors_[v].push_back(u);
    }
  // connected components by iterative flood fill
  component_.assign(cell_of_.size(), -1);
  std::vector<VertexId> stack;
  for (size_t s = 0; s < cell_of_.size(); ++s) {
    if (component_[s] != -1) continue;
    component_[s] = num_components_;
    stack.push_back(static_cast<VertexId>(s));
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      for (VertexId u : neighbors_[v])
        if (component_[u] == -1) {
          component_[u] = num_components_;
          stack.push_back(u);
        }
    }
    ++num_components_;
  }
}

bool Grid::adjacent(VertexId u, VertexId v) const { return manhattan(u, v) == 1; }

int Grid::manhattan(VertexId u, VertexId v) const {
  return std::abs(cell_of_[u].x - cell_of_[v].x) + std::abs(cell_of_[u].y - cell_of_[v].y);
}

double Grid::obstacle_ratio() const {
  return 1.0 - static_cast<double>(num_vertices()) / static_cast<double>(num_cells());
}

double Grid::corridor_share() const {
  if (num_vertices() == 0) return 0;
  int narrow = 0;
  for (const auto& nb : neighbors_) narrow += nb.size() <= 2;
  return static_cast<double>(narrow) / num_vertices();
}

std::vector<std::string> Grid::rows() const {
  std::vector<std::string> out(height_, std::string(width_, '@'));
  for (const auto& c : cell_of_) out[c.y][c.x] = '.';
  return out;
}

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines = split(text, '\n');
  for (auto& l : lines)
    if (!l.empty() && l.back() == '\r') l.pop_back();
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

int header_value(const std::string& line, const std::string& key, const std::string& name,
                 int lineno) {
  const auto parts = split(trim(line), ' ');
  if (parts.size() != 2 || parts[0] != key)
    throw ParseError(name, lineno, "expected '" + key + " <n>', found '" + line + "'");
  const auto v = parse_int(parts[1]);
  if (!v || *v <= 0 || *v > 100000)
    throw ParseError(name, lineno,
                     "'" + key + "' must be a positive integer, found '" + parts[1] + "'");
  return static_cast<int>(*v);
}

}  // namespace

Grid parse_movingai_map(const std::string& text, const std::string& name) {
  const auto lines = lines_of(text);
  if (lines.empty()) throw ParseError(name, 0, "empty map file");
  if (trim(lines[0]) != "type octile")
    throw ParseError(name, 1, "expected 'type octile', found '" + lines[0] + "'");
  int height = 0, width = 0;
  size_t i = 1;
  // height and width may come in either order
  for (; i < lines.size() && i <= 2; ++i) {
    const std::string t = trim(lines[i]);
    if (starts_with(t, "height"))
      height = header_value(t, "height", name, static_cast<int>(i + 1));
    else if (starts_with(t, "width"))
      width = header_value(t, "width", name, static_cast<int>(i + 1));
    else
      throw ParseError(name, static_cast<int>(i + 1),
                       "expected 'height <n>' or 'width <n>', found '" + lines[i] + "'");
  }
  if (height == 0 || width == 0) throw ParseError(name, 3, "missing 'height' or 'width' line");
  if (i >= lines.size() || trim(lines[i]) != "map")
    throw ParseError(name, static_cast<int>(i + 1), "expected 'map' after the header");
  ++i;
  if (lines.size() - i < static_cast<size_t>(height))
    throw ParseError(name, static_cast<int>(lines.size() + 1),
                     "map has " + std::to_string(lines.size() - i) + " rows, header says height " +
                         std::to_string(height));
  std::vector<bool> free_cells(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y, ++i) {
    const std::string& row = lines[i];
    const int lineno = static_cast<int>(i + 1);
    if (static_cast<int>(row.size()) != width)
      throw ParseError(name, lineno,
                       "row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                           " cells, header says width " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = row[x];
      if (c == '.' || c == 'G' || c == 'S')
        free_cells[y * width + x] = true;
      else if (c == '@' || c == 'O' || c == 'T' || c == 'W')
        free_cells[y * width + x] = false;
      else
        throw ParseError(
            name, lineno,
            std::string("unknown map character '") + c + "' at x=" + std::to_string(x));
    }
  }
  for (; i < lines.size(); ++i)
    if (!trim(lines[i]).empty())
      throw ParseError(name, static_cast<int>(i + 1),
                       "extra row after " + std::to_string(height) + " map rows");
  return Grid(width, height, free_cells, basename(name));
}

Grid parse_pogema_map(const std::string& text, const std::string& name) {
  std::vector<std::string> rows;
  std::vector<int> row_lines;
  const auto lines = lines_of(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    if (t.empty()) continue;
    rows.push_back(t);
    row_lines.push_back(static_cast<int>(i + 1));
  }
  if (rows.empty()) throw ParseError(name, 0, "empty map file");
  const int width = static_cast<int>(rows[0].size());
  const int height = static_cast<int>(rows.size());
  std::vector<bool> free_cells(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    if (static_cast<int>(rows[y].size()) != width)
      throw ParseError(name, row_lines[y],
                       "row has " + std::to_string(rows[y].size()) + " cells, the first row has " +
                           std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = rows[y][x];
      if (c == '.')
        free_cells[y * width + x] = true;
      else if (c == '#')
        free_cells[y * width + x] = false;
      else
        throw ParseError(
            name, row_lines[y],
            std::string("unknown map character '") + c + "' at x=" + std::to_string(x));
    }
  }
  return Grid(width, height, free_cells, basename(name));
}

Grid load_grid(const std::string& path) {
  const std::string text = read_file(path);
  if (starts_with(text, "type ")) return parse_movingai_map(text, path);
  return parse_pogema_map(text, path);
}

std::string to_movingai_map(const Grid& g) {
  std::ostringstream out;
  out << "type octile\nheight " << g.height() << "\nwidth " << g.width() << "\nmap\n";
  for (const auto& row : g.rows()) out << row << '\n';
  return out.str();
}

std::string map_fingerprint(const Grid& g) {
  std::string cells;
  cells.reserve(static_cast<size_t>(g.width()) * g.height());
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) cells += g.is_free(x, y) ? '.' : '@';
  return std::to_string(g.width()) + "x" + std::to_string(g.height()) + "-" + hex16(fnv1a(cells));
}

}  // namespace lagat
