#include "lagat/mapf/instance.hpp"

#include <fstream>
#include <sstream>
#include <unordered_map>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace {
std::string at(const Grid& g, VertexId v) {
  return "(" + std::to_string(g.x(v)) + "," + std::to_string(g.y(v)) + ")";
}
}  // namespace

void check_instance(const Instance& ins, const std::string& origin) {
  const Grid& g = *ins.grid;
  if (ins.starts.size() != ins.goals.size())
    throw Error(origin + ": " + std::to_string(ins.starts.size()) + " starts but " +
                std::to_string(ins.goals.size()) + " goals");
  std::unordered_map<VertexId, int> start_of, goal_of;
  for (int i = 0; i < ins.num_agents(); ++i) {
    const VertexId s = ins.starts[i], t = ins.goals[i];
    if (s < 0 || s >= g.num_vertices() || t < 0 || t >= g.num_vertices())
      throw Error(origin + ": agent " + std::to_string(i) +
                  " has a start or goal that is not a free cell");
    if (auto [it, ok] = start_of.emplace(s, i); !ok)
      throw Error(origin + ": agents " + std::to_string(it->second) + " and " + std::to_string(i) +
                  " share the start " + at(g, s));
    if (auto [it, ok] = goal_of.emplace(t, i); !ok)
      throw Error(origin + ": agents " + std::to_string(it->second) + " and " + std::to_string(i) +
                  " share the goal " + at(g, t));
    if (g.components()[s] != g.components()[t])
      throw Error(origin + ": agent " + std::to_string(i) + ": goal " + at(g, t) +
                  " is unreachable from start " + at(g, s));
  }
}

Instance load_instance(std::shared_ptr<const Grid> grid, const std::string& scen_path, int n) {
  return parse_scen(std::move(grid), read_file(scen_path), scen_path, n);
}

Instance parse_scen(std::shared_ptr<const Grid> grid, const std::string& text,
                    const std::string& scen_path, int n) {
  std::istringstream in(text);
  const Grid& g = *grid;
  Instance ins;
  ins.grid = grid;
  ins.scen_path = scen_path;
  std::unordered_map<VertexId, int> start_line, goal_line;
  std::string line;
  int lineno = 0;
  while ((n <= 0 || ins.num_agents() < n) && std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (lineno == 1 && starts_with(t, "version")) continue;
    auto f = split(t, '\t');
    if (f.size() < 8) {  // tolerate space-separated files too
      std::vector<std::string> ws;
      std::istringstream ss(t);
      for (std::string w; ss >> w;) ws.push_back(w);
      f = ws;
    }
    if (f.size() < 8 || f.size() > 9)
      throw ParseError(scen_path, lineno,
                       "expected 'bucket map width height sx sy gx gy optimal', found " +
                           std::to_string(f.size()) + " fields");
    const auto w = parse_int(f[2]), h = parse_int(f[3]);
    if (!w || !h || *w != g.width() || *h != g.height())
      throw ParseError(scen_path, lineno,
                       "the scen is for a " + f[2] + "x" + f[3] + " map, but map " + g.name() +
                           " is " + std::to_string(g.width()) + "x" + std::to_string(g.height()) +
                           " (wrong map for this scen?)");
    int v[4];
    for (int k = 0; k < 4; ++k) {
      const auto p = parse_int(f[4 + k]);
      if (!p)
        throw ParseError(scen_path, lineno, "coordinate '" + f[4 + k] + "' is not an integer");
      v[k] = static_cast<int>(*p);
    }
    const int agent = ins.num_agents();
    auto place = [&](int x, int y, const char* what) {
      if (!g.in_bounds(x, y))
        throw ParseError(scen_path, lineno,
                         std::string("agent ") + std::to_string(agent) + ": " + what + " (" +
                             std::to_string(x) + "," + std::to_string(y) + ") is off the " +
                             std::to_string(g.width()) + "x" + std::to_string(g.height()) + " map");
      const VertexId id = g.vertex(x, y);
      if (id == kNoVertex)
        throw ParseError(scen_path, lineno,
                         std::string("agent ") + std::to_string(agent) + ": " + what + " (" +
                             std::to_string(x) + "," + std::to_string(y) + ") is on an obstacle");
      return id;
    };
    const VertexId s = place(v[0], v[1], "start");
    const VertexId goal = place(v[2], v[3], "goal");
    if (auto [it, ok] = start_line.emplace(s, lineno); !ok)
      throw ParseError(scen_path, lineno,
                       "agent " + std::to_string(agent) + ": start " + at(g, s) +
                           " duplicates the start on line " + std::to_string(it->second));
    if (auto [it, ok] = goal_line.emplace(goal, lineno); !ok)
      throw ParseError(scen_path, lineno,
                       "agent " + std::to_string(agent) + ": goal " + at(g, goal) +
                           " duplicates the goal on line " + std::to_string(it->second));
    if (g.components()[s] != g.components()[goal])
      throw ParseError(scen_path, lineno,
                       "agent " + std::to_string(agent) + ": goal " + at(g, goal) +
                           " is unreachable from start " + at(g, s));
    ins.starts.push_back(s);
    ins.goals.push_back(goal);
  }
  if (n > 0 && ins.num_agents() < n)
    throw Error(scen_path + ": asked for " + std::to_string(n) + " agents, the file has only " +
                std::to_string(ins.num_agents()));
  if (ins.num_agents() == 0) throw Error(scen_path + ": no agents in the file");
  return ins;
}

Instance load_instance(const std::string& map_path, const std::string& scen_path, int n) {
  auto grid = std::make_shared<const Grid>(load_grid(map_path));
  Instance ins = load_instance(grid, scen_path, n);
  ins.map_path = map_path;
  return ins;
}

std::string to_movingai_scen(const Instance& ins, const std::string& map_name) {
  const Grid& g = *ins.grid;
  std::ostringstream out;
  out << "version 1\n";
  for (int i = 0; i < ins.num_agents(); ++i) {
    const int d = bfs_distances(g, ins.goals[i])[ins.starts[i]];
    out << d / 4 << '\t' << map_name << '\t' << g.width() << '\t' << g.height() << '\t'
        << g.x(ins.starts[i]) << '\t' << g.y(ins.starts[i]) << '\t' << g.x(ins.goals[i]) << '\t'
        << g.y(ins.goals[i]) << '\t' << d << '\n';
  }
  return out.str();
}

}  // namespace lagat
