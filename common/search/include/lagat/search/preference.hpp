#pragma once
// PIBT candidate ordering. By default an agent prefers the candidate with the
// smaller cost-to-go, ties broken at random. A PreferenceProvider (LaGAT's
// model) may instead score the five moves of every agent ONCE per high-level
// node; agents in that node's `unguided` set keep the default ordering.
#include <memory>
#include <vector>

#include "lagat/mapf/action.hpp"
#include "lagat/mapf/config.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat {

// Moves are indexed as lagat::Action (common/obs): 0 stay, 1 up, 2 down, 3 left, 4 right.

// Scores of every agent's moves at one configuration: higher = preferred.
// Sub-class it to keep provider data (e.g. encoder outputs) with the node.
struct Guidance {
  virtual ~Guidance() = default;
  std::vector<float> scores;  // num_agents * kNumActions, scores[i * 5 + action]
  // Agents the provider leaves to the default ordering at this node (e.g. the model
  // is not confident about them); empty: none.
  std::vector<char> deferred;
  bool defers(int agent) const { return !deferred.empty() && deferred[agent]; }
  float score(int agent, Action a) const {
    return scores[agent * kNumActions + static_cast<int>(a)];
  }
};

class HNode;

class PreferenceProvider {
 public:
  virtual ~PreferenceProvider() = default;
  // Called once per high-level node, before its first successor is generated,
  // for all agents at once. `node.parent()` (and its guidance) may be read, e.g.
  // to reuse work for agents whose surroundings did not change. Returning
  // nullptr means "default preference for everyone at this node".
  virtual std::shared_ptr<const Guidance> guide(const HNode& node) = 0;
};

}  // namespace lagat
