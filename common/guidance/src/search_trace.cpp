#include "lagat/guidance/search_trace.hpp"

#include <algorithm>
#include <sstream>

#include "lagat/search/hnode.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace {

const std::vector<std::string> kColumns = {
    "event",         "node",         "depth",          "g",        "agents", "guided", "unguided",
    "top_prob_mean", "top_prob_min", "low_confidence", "released", "ms"};

int unguided_count(const HNode& node) {
  return static_cast<int>(std::count(node.unguided.begin(), node.unguided.end(), 1));
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

}  // namespace

SearchTrace::SearchTrace() : start_(std::chrono::steady_clock::now()) {}

TraceRow SearchTrace::base(const std::string& event, const HNode& node) const {
  TraceRow r;
  r.event = event;
  r.node = node.id();
  for (const HNode* p = node.parent(); p != nullptr; p = p->parent()) ++r.depth;
  r.g = node.g();
  r.agents = static_cast<int>(node.config().size());
  r.unguided = unguided_count(node);
  r.guided = r.agents - r.unguided;
  r.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  return r;
}

void SearchTrace::on_guided(const HNode& node, const Guidance& guidance) {
  TraceRow r = base("guide", node);
  if (!guidance.deferred.empty()) {  // the confidence gate's agents are on cost-to-go too
    r.unguided = 0;
    for (int i = 0; i < r.agents; ++i)
      r.unguided += guidance.defers(i) || (!node.unguided.empty() && node.unguided[i]);
    r.guided = r.agents - r.unguided;
  }
  double sum = 0, least = 1;
  int low = 0;
  for (int i = 0; i < r.agents; ++i) {
    float top = 0;
    for (int a = 0; a < kNumActions; ++a) top = std::max(top, guidance.scores[i * kNumActions + a]);
    sum += top;
    least = std::min(least, static_cast<double>(top));
    if (top < 0.5f) ++low;
  }
  r.top_prob_mean = r.agents > 0 ? sum / r.agents : 0;
  r.top_prob_min = r.agents > 0 ? least : 0;
  r.low_confidence = low;
  std::lock_guard<std::mutex> lock(mu_);
  rows_.push_back(std::move(r));
}

void SearchTrace::on_released(const HNode& ancestor, const std::vector<int>& agents) {
  TraceRow r = base("release", ancestor);
  r.released = agents;
  std::lock_guard<std::mutex> lock(mu_);
  rows_.push_back(std::move(r));
}

std::vector<TraceRow> SearchTrace::rows() const {
  std::lock_guard<std::mutex> lock(mu_);
  return rows_;
}

void SearchTrace::write_csv(const std::string& path) const {
  const std::vector<TraceRow> rows = this->rows();
  write_file_atomically(path, [&](std::ostream& out) {
    out << csv_line(kColumns) << "\n";
    for (const TraceRow& r : rows) {
      std::vector<std::string> ids;
      for (const int a : r.released) ids.push_back(std::to_string(a));
      const bool guide = r.event == "guide";
      out << csv_line({r.event, std::to_string(r.node), std::to_string(r.depth),
                       std::to_string(r.g), std::to_string(r.agents), std::to_string(r.guided),
                       std::to_string(r.unguided), guide ? num(r.top_prob_mean) : "",
                       guide ? num(r.top_prob_min) : "",
                       guide ? std::to_string(r.low_confidence) : "", join(ids, ";"), num(r.ms)})
          << "\n";
    }
  });
}

std::set<int> released_agents(const std::string& trace_csv) {
  const CsvTable t = read_csv(trace_csv);
  if (!t.has_column("event") || !t.has_column("released"))
    throw ParseError(trace_csv, 1, "not a solve --trace file (no event and released columns)");
  std::set<int> out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& ids = t.at(r, "released");
    if (ids.empty()) continue;
    for (const std::string& id : split(ids, ';')) {
      const auto v = parse_int(id);
      if (!v || *v < 0)
        throw ParseError(trace_csv, t.row_lines[r], "released: '" + id + "' is not an agent id");
      out.insert(static_cast<int>(*v));
    }
  }
  return out;
}

}  // namespace lagat
