#pragma once
// LaGAT's guidance of one search (a SearchGuide, planner.hpp): the model's PIBT
// preferences and deadlock detection, set up from the solve options. The top
// search gets one; with SolveOptions::guide_recursive the helpers' recursive
// LaCAM* calls get one each (RecursiveGuides), each with its own observation
// builder, encoder cache and detector: the model itself is shared (ActionModel
// is const and thread-safe).
#include <memory>
#include <mutex>

#include "lagat/guidance/action_model.hpp"
#include "lagat/guidance/deadlock_detector.hpp"
#include "lagat/guidance/guided_preference.hpp"
#include "lagat/guidance/solve_mode.hpp"
#include "lagat/search/planner.hpp"

namespace lagat {

class LagatGuide : public SearchGuide {
 public:
  // `model`, `ins` and `dist` must outlive the guide.
  LagatGuide(const ActionModel& model, const Instance& ins, const DistTable& dist,
             const SolveOptions& o);
  GuidedPreference& guided() { return *pref_; }
  const GuidedPreference& guided() const { return *pref_; }
  DeadlockDetector* detector() { return dd_.get(); }  // nullptr with --no-dd
  const DeadlockDetector* detector() const { return dd_.get(); }

 private:
  std::unique_ptr<GuidedPreference> pref_;
  std::unique_ptr<DeadlockDetector> dd_;
};

// The helpers' recursive calls guided by the model (PlannerHooks::recursive_guide),
// and what their guides did, summed when each call ends.
class RecursiveGuides {
 public:
  // `model` and `o` must outlive the factory() calls.
  RecursiveGuides(const ActionModel& model, const SolveOptions& o) : model_(model), o_(o) {}
  RecursiveGuideFactory factory();
  long long calls() const;         // recursive calls guided
  GuidanceStats guidance() const;  // their model calls, summed

 private:
  class Guide;
  void add(const Guide& g);

  const ActionModel& model_;
  const SolveOptions& o_;
  mutable std::mutex mu_;
  long long calls_ = 0;
  GuidanceStats guidance_;
};

}  // namespace lagat
