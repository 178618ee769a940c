#pragma once
// `dataset inspect`: what a store holds, as plain text (counts, agent-steps,
// sizes, per-kind and per-map summaries).
#include <string>

namespace lagat {

// `max_maps` limits the per-map table (largest maps by agent-steps first).
std::string inspect_store(const std::string& path, int max_maps = 20);

}  // namespace lagat
