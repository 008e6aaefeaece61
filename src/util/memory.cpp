#include "util/memory.h"

#include <sys/resource.h>
#include <sys/sysinfo.h>

#include <algorithm>
#include <cstdio>

namespace strale::util {

std::uint64_t memory_ceiling() {
  std::uint64_t ceiling = UINT64_MAX;
  struct sysinfo si {};
  if (sysinfo(&si) == 0)
    ceiling = (std::uint64_t(si.totalram) + si.totalswap) * std::max<std::uint64_t>(si.mem_unit, 1);
  for (int which : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit rl {};
    if (getrlimit(which, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
      ceiling = std::min<std::uint64_t>(ceiling, rl.rlim_cur);
  }
  return ceiling;
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[64];
  if (bytes >= 1000000000ull)
    std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  else if (bytes >= 1000000ull)
    std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
  else if (bytes >= 1000ull)
    std::snprintf(buf, sizeof buf, "%.0f kB", bytes / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
  return buf;
}

std::optional<std::string> too_big(std::uint64_t need, const std::string& what) {
  std::uint64_t have = memory_ceiling();
  if (need <= have) return std::nullopt;
  return what + " needs " + format_bytes(need) + "; this machine has " + format_bytes(have);
}

}  // namespace strale::util
