// The progress line on stderr while rendering: rows done, elapsed time, estimate.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace strale::app {

class Progress {
 public:
  // `rows`: the rows of the region rendered. The renderer counts rows over all its passes
  // (anti-aliasing makes two), so the line names the pass rather than a row count the image
  // does not have.
  Progress(std::FILE* out, int rows)
      : out_(out), rows_(rows > 0 ? rows : 1), start_(Clock::now()), last_(start_) {}
  // `done` of `total` rows over all passes. May be called from any render thread.
  void update(int done, int total);
  // Ends the line, so the statistics start on a fresh one.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::FILE* out_;
  int rows_;
  std::mutex mutex_;
  Clock::time_point start_, last_;
  bool printed_ = false;
};

std::string format_duration(double seconds);

}  // namespace strale::app
