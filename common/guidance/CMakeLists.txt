# lagat_guidance: LaGAT's parts on top of the search core, torch-free (docs/design.md §7):
# the model's PIBT preferences (GuidedPreference), deadlock detection
# (Algorithm 2, DeadlockDetector), the CS-PIBT rollout (policy + PIBT shield, also
# for DAgger), the solve stage's single-instance runner and its trace (SearchTrace). The
# model is reached through the ActionModel interface (solve adapts lagat::Policy).
add_library(lagat_guidance
  src/guided_preference.cpp src/deadlock_detector.cpp src/cspibt.cpp
  src/lagat_guide.cpp src/model_signals.cpp src/search_trace.cpp src/seed_signal_source.cpp src/solve_mode.cpp src/solve_runner.cpp)
target_include_directories(lagat_guidance PUBLIC include)
target_link_libraries(lagat_guidance PUBLIC lagat_search lagat_obs lagat_mapf lagat_util Threads::Threads
                      PRIVATE lagat_inference)
