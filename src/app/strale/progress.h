// The progress line on stderr while rendering: rows done, elapsed time, estimate.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>

namespace strale::app {

class Progress {
 public:
  explicit Progress(std::FILE* out) : out_(out), start_(Clock::now()), last_(start_) {}
  // May be called from any render thread.
  void update(int done, int total);
  // Ends the line, so the statistics start on a fresh one.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::FILE* out_;
  std::mutex mutex_;
  Clock::time_point start_, last_;
  bool printed_ = false;
};

std::string format_duration(double seconds);

}  // namespace strale::app
