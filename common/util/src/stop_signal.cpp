#include "lagat/util/stop_signal.hpp"

#include <time.h>

#include <csignal>

namespace lagat {

namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_first_s = 0;  // CLOCK_MONOTONIC seconds of the first signal

long monotonic_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<long>(t.tv_sec);
}

extern "C" void on_stop_signal(int sig) {
  if (g_signal == 0) {
    g_signal = sig;
    g_first_s = static_cast<std::sig_atomic_t>(monotonic_s());
    return;
  }
  // The same request often arrives twice at once (a job's process group and the make
  // that ran the stage both pass it on); asked again a second or more later: stop now.
  if (monotonic_s() - g_first_s >= 2) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

bool stop_requested() { return g_signal != 0; }

int stop_signal() { return g_signal; }

}  // namespace lagat
