#include "lagat/guidance/lagat_guide.hpp"

namespace lagat {

LagatGuide::LagatGuide(const ActionModel& model, const Instance& ins, const DistTable& dist,
                       const SolveOptions& o)
    : pref_(std::make_unique<GuidedPreference>(model, ins, dist, o.encoder_cache)) {
  pref_->set_confidence_gate(o.gate);
  preference = pref_.get();
  if (o.deadlock_detection) {
    dd_ = std::make_unique<DeadlockDetector>(*ins.grid, ins.goals, o.dd_depth);
    node_hook = dd_.get();
  }
}

// One recursive call's guide: reports its counts to the owner when the call ends.
class RecursiveGuides::Guide : public LagatGuide {
 public:
  Guide(RecursiveGuides& owner, const Instance& sub, const DistTable& dist)
      : LagatGuide(owner.model_, sub, dist, owner.o_), owner_(owner) {}
  ~Guide() override { owner_.add(*this); }

 private:
  RecursiveGuides& owner_;
};

RecursiveGuideFactory RecursiveGuides::factory() {
  return [this](const Instance& sub, const DistTable& dist) -> std::unique_ptr<SearchGuide> {
    return std::make_unique<Guide>(*this, sub, dist);
  };
}

void RecursiveGuides::add(const Guide& g) {
  const GuidanceStats s = g.guided().stats();
  std::lock_guard<std::mutex> lock(mu_);
  ++calls_;
  guidance_.calls += s.calls;
  guidance_.featurise_ms += s.featurise_ms;
  guidance_.inference_ms += s.inference_ms;
  guidance_.encoder_hits += s.encoder_hits;
  guidance_.encoder_misses += s.encoder_misses;
  guidance_.agents_deferred += s.agents_deferred;
}

long long RecursiveGuides::calls() const {
  std::lock_guard<std::mutex> lock(mu_);
  return calls_;
}

GuidanceStats RecursiveGuides::guidance() const {
  std::lock_guard<std::mutex> lock(mu_);
  return guidance_;
}

}  // namespace lagat
