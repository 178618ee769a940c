#pragma once
#include <spdlog/spdlog.h>

namespace lagat {

// Structured stderr logs for every stage: -v 0 warnings only, 1 info (default), 2+ debug.
void init_logging(int verbosity);

}  // namespace lagat
