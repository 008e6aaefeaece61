#include "app/strale/progress.h"

#include <algorithm>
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
  const int passes = std::max(1, (total + rows_ - 1) / rows_);
  const int pass = std::clamp(done > 0 ? (done - 1) / rows_ + 1 : 1, 1, passes);
  const int row = done - (pass - 1) * rows_;
  char pass_text[32] = "";
  if (passes > 1) std::snprintf(pass_text, sizeof pass_text, ", pass %d of %d", pass, passes);
  std::fprintf(out_, "\rRendering: %d of %d rows%s (%d%%), %s elapsed, %s left   ", row, rows_,
               pass_text, total > 0 ? int(100.0 * done / total) : 100,
               format_duration(elapsed).c_str(), format_duration(left).c_str());
  std::fflush(out_);
  printed_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (printed_) std::fputc('\n', out_);
  printed_ = false;
}

}  // namespace strale::app
