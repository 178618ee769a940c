#pragma once
// A LaGAT search as a table, for debugging the guidance (solve --trace FILE):
// one row per guided high-level node (event "guide": the model scored its
// configuration) and one per deadlock release (event "release": the detector took
// agents off an ancestor's guidance and reopened it). Columns:
//   event,node,depth,g,agents,guided,unguided,top_prob_mean,top_prob_min,
//   low_confidence,released,ms
// node: the HNode's id; depth: steps from the root; guided/unguided: agents that
// follow the model at the node / that keep cost-to-go (its unguided set); top_prob_*:
// mean and least over agents of the model's highest move probability;
// low_confidence: agents whose top probability is below 0.5; released: agent ids
// (';'-separated) taken off guidance by this release; ms: since the trace began.
// Thread-safe (the search thread writes; a helper thread may too).
#include <chrono>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "lagat/search/preference.hpp"

namespace lagat {

class HNode;

struct TraceRow {
  std::string event;  // "guide" or "release"
  long long node = 0;
  int depth = 0, g = 0, agents = 0, guided = 0, unguided = 0;
  double top_prob_mean = -1, top_prob_min = -1;  // -1: not a guide row
  int low_confidence = -1;
  std::vector<int> released;
  double ms = 0;
};

class SearchTrace {
 public:
  SearchTrace();
  void on_guided(const HNode& node, const Guidance& guidance);
  void on_released(const HNode& ancestor, const std::vector<int>& agents);

  std::vector<TraceRow> rows() const;
  // Atomic; throws lagat::Error when it cannot be written.
  void write_csv(const std::string& path) const;

 private:
  TraceRow base(const std::string& event, const HNode& node) const;
  mutable std::mutex mu_;
  std::vector<TraceRow> rows_;
  std::chrono::steady_clock::time_point start_;
};

// The agents a trace file (write_csv's) records as released, in id order; throws
// lagat::ParseError (file, line) on a file that is not a trace.
std::set<int> released_agents(const std::string& trace_csv);

}  // namespace lagat
