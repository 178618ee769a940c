# The LaCAM* search core shared by expert, train (DAgger) and solve (LaGAT),
# plus the expert on one instance (expert_run: validated, staged time limits).
add_library(lagat_search
  src/expert_run.cpp src/hnode.cpp src/improver.cpp src/pibt.cpp src/planner.cpp src/scatter.cpp
  src/scatter_collisions.cpp src/search_flags.cpp src/search_result.cpp src/shortcut.cpp
  src/unguided_rival.cpp)
target_include_directories(lagat_search PUBLIC include)
target_link_libraries(lagat_search PUBLIC lagat_mapf lagat_util TBB::tbb Threads::Threads)
# The helpers' LNS refinement (lacam3's refiner) is common/refine's LnsSession.
target_link_libraries(lagat_search PUBLIC lagat_refine)
