#include "app/strale/progress.h"

#include <string>

namespace strale::app {

std::string format_duration(double s) {
  if (s < 0) s = 0;
  long total = long(s + 0.5);
  char buf[32];
  if (total >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", total / 60, total % 60);
  return buf;
}

void Progress::update(int done, int total) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto now = Clock::now();
  // At most four updates a second, but always the last one.
  if (done < total && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double left = done > 0 ? elapsed * (total - done) / done : 0;
  std::fprintf(out_, "\rRendering: %d of %d rows (%d%%), %s elapsed, %s left   ", done, total,
               total > 0 ? int(100.0 * done / total) : 100, format_duration(elapsed).c_str(),
               format_duration(left).c_str());
  std::fflush(out_);
  printed_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (printed_) std::fputc('\n', out_);
  printed_ = false;
}

}  // namespace strale::app
