#include "lagat/mapf/result_io.hpp"

#include <cmath>
#include <sstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

const std::string* ResultFile::find(const std::string& key) const {
  for (const auto& kv : fields)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

long long ResultFile::get_int(const std::string& key, const std::string& origin) const {
  const std::string* v = find(key);
  if (v == nullptr) throw Error(origin + ": no '" + key + "=' line");
  const auto p = parse_int(*v);
  if (!p) throw Error(origin + ": '" + key + "=" + *v + "' is not an integer");
  return *p;
}

void ResultFile::set(const std::string& key, const std::string& value) {
  for (auto& kv : fields)
    if (kv.first == key) {
      kv.second = value;
      return;
    }
  fields.emplace_back(key, value);
}

namespace {

std::string format_ms(double ms) {
  // lacam3 streams a double: integral values print without a fraction.
  std::ostringstream out;
  out << ms;
  return out.str();
}

void append_cells(std::string& out, const std::vector<Cell>& cells) {
  for (const Cell& c : cells) {
    out += '(';
    out += std::to_string(c.x);
    out += ',';
    out += std::to_string(c.y);
    out += "),";
  }
}

// "(x,y),(x,y),..." with an optional trailing comma.
std::vector<Cell> parse_cells(const std::string& s, const std::string& origin, int lineno) {
  std::vector<Cell> out;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ',' || s[i] == ' ') {
      ++i;
      continue;
    }
    if (s[i] != '(')
      throw ParseError(origin, lineno, "expected '(' at column " + std::to_string(i + 1));
    const size_t close = s.find(')', i);
    if (close == std::string::npos)
      throw ParseError(origin, lineno, "unclosed '(' at column " + std::to_string(i + 1));
    const auto xy = split(s.substr(i + 1, close - i - 1), ',');
    const auto x = xy.size() == 2 ? parse_int(trim(xy[0])) : std::nullopt;
    const auto y = xy.size() == 2 ? parse_int(trim(xy[1])) : std::nullopt;
    if (!x || !y)
      throw ParseError(origin, lineno,
                       "'" + s.substr(i, close - i + 1) + "' is not a coordinate (x,y)");
    out.push_back({static_cast<int>(*x), static_cast<int>(*y)});
    i = close + 1;
  }
  return out;
}

}  // namespace

ResultFile make_result(const Instance& ins, const Solution& sol, const SolveStats& stats) {
  const Grid& g = *ins.grid;
  const DistTable dist(ins);
  Metrics m;
  if (!sol.empty()) m = compute_metrics(ins, sol, dist);
  m.soc_lb = sum_of_costs_lower_bound(ins, dist);
  m.makespan_lb = makespan_lower_bound(ins, dist);
  m.sum_of_loss_lb = m.soc_lb;
  ResultFile r;
  const std::string map_name = ins.map_path.empty() ? g.name() : basename(ins.map_path);
  r.fields = {{"agents", std::to_string(ins.num_agents())},
              {"map_file", map_name},
              {"solver", stats.solver},
              {"solved", sol.empty() ? "0" : "1"},
              {"soc", std::to_string(m.soc)},
              {"soc_lb", std::to_string(m.soc_lb)},
              {"makespan", std::to_string(m.makespan)},
              {"makespan_lb", std::to_string(m.makespan_lb)},
              {"sum_of_loss", std::to_string(m.sum_of_loss)},
              {"sum_of_loss_lb", std::to_string(m.sum_of_loss_lb)},
              {"comp_time", format_ms(std::round(stats.comp_time_ms))},
              {"seed", std::to_string(stats.seed)}};
  for (const auto& kv : stats.extra) r.fields.push_back(kv);
  r.starts = cells_of(g, ins.starts);
  r.goals = cells_of(g, ins.goals);
  for (const Config& c : sol) r.solution.push_back(cells_of(g, c));
  return r;
}

std::string format_result(const ResultFile& r) {
  std::string out;
  for (const auto& kv : r.fields) out += kv.first + "=" + kv.second + "\n";
  out += "starts=";
  append_cells(out, r.starts);
  out += "\ngoals=";
  append_cells(out, r.goals);
  out += "\nsolution=\n";
  for (size_t t = 0; t < r.solution.size(); ++t) {
    out += std::to_string(t);
    out += ':';
    append_cells(out, r.solution[t]);
    out += '\n';
  }
  return out;
}

ResultFile parse_result(const std::string& text, const std::string& origin) {
  ResultFile r;
  bool in_solution = false;
  std::istringstream in(text);
  std::string raw;
  int lineno = 0;
  while (std::getline(in, raw)) {
    ++lineno;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (in_solution) {
      const size_t colon = line.find(':');
      const auto t = colon == std::string::npos ? std::nullopt : parse_int(line.substr(0, colon));
      if (!t)
        throw ParseError(
            origin, lineno,
            "expected 't:(x,y),...' in the solution, found '" + line.substr(0, 40) + "'");
      if (*t != static_cast<long long>(r.solution.size()))
        throw ParseError(origin, lineno,
                         "solution step " + std::to_string(*t) + " where step " +
                             std::to_string(r.solution.size()) + " was expected");
      r.solution.push_back(parse_cells(line.substr(colon + 1), origin, lineno));
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ParseError(origin, lineno, "expected 'key=value', found '" + line.substr(0, 40) + "'");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "starts") {
      r.starts = parse_cells(value, origin, lineno);
    } else if (key == "goals") {
      r.goals = parse_cells(value, origin, lineno);
    } else if (key == "solution") {
      in_solution = true;
    } else {
      if (r.find(key) != nullptr) throw ParseError(origin, lineno, "duplicate key '" + key + "'");
      r.fields.emplace_back(key, value);
    }
  }
  if (r.find("agents") == nullptr)
    throw ParseError(origin, 0, "no 'agents=' line: not a lacam3 result file");
  return r;
}

ResultFile read_result(const std::string& path) { return parse_result(read_file(path), path); }

void write_result(const std::string& path, const ResultFile& r) {
  write_file_atomically(path, format_result(r));
}

}  // namespace lagat

namespace lagat {

ResultCheck check_result(const Instance& ins, const ResultFile& r) {
  ResultCheck c;
  const std::string* solved = r.find("solved");
  if (solved != nullptr && *solved != "1") {
    c.problem = "the file reports solved=" + *solved + " (no solution)";
    return c;
  }
  if (const std::string* agents = r.find("agents");
      agents != nullptr && *agents != std::to_string(ins.num_agents())) {
    c.problem = "the file has agents=" + *agents + " but the instance has " +
                std::to_string(ins.num_agents());
    // a different agent count shows up below as a missing agent too; report the cause
    return c;
  }
  c.violation = find_violation(ins, r.solution);
  if (c.violation) {
    c.problem = c.violation->describe();
    return c;
  }
  c.metrics = compute_metrics(ins, to_solution(*ins.grid, r.solution));
  const std::pair<const char*, int> claims[] = {{"soc", c.metrics.soc},
                                                {"soc_lb", c.metrics.soc_lb},
                                                {"makespan", c.metrics.makespan},
                                                {"makespan_lb", c.metrics.makespan_lb},
                                                {"sum_of_loss", c.metrics.sum_of_loss}};
  for (const auto& [key, value] : claims) {
    const std::string* v = r.find(key);
    if (v != nullptr && *v != std::to_string(value)) {
      c.problem = std::string("the file claims ") + key + "=" + *v + " but the solution gives " +
                  std::to_string(value);
      return c;
    }
  }
  c.valid = true;
  return c;
}

}  // namespace lagat
