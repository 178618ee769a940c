#include "lagat/util/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace lagat {

void init_logging(int verbosity) {
  auto logger = spdlog::stderr_color_mt("lagat");
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(verbosity <= 0   ? spdlog::level::warn
                    : verbosity == 1 ? spdlog::level::info
                                     : spdlog::level::debug);
}

}  // namespace lagat
