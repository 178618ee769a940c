#pragma once
// A one-line progress bar on stderr for long work (redrawn at most ~10 times a
// second; plain periodic lines when stderr is not a terminal, so cluster logs
// stay readable). Thread-safe: tick() may be called from worker threads.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace lagat {

class ProgressBar {
 public:
  ProgressBar(std::string label, long long total, bool enabled = true);
  ~ProgressBar();
  void tick(long long n = 1);
  void set_status(const std::string& status);  // shown after the counts
  void finish();

 private:
  void draw(bool final);
  std::string label_;
  long long total_;
  bool enabled_;
  bool tty_;
  std::atomic<long long> done_{0};
  std::mutex mu_;
  std::string status_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace lagat
