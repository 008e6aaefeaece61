// Up-front refusal of allocations that cannot succeed: a 20000x20000 image map or +W65535
// +H65535 should say what it needs, naming the file, not die later of "out of memory".
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace strale::util {

// The most memory this process can hope to get: physical memory plus swap, lowered by an
// address-space or data limit (ulimit -v / -d) when one is set.
std::uint64_t memory_ceiling();

// "1.2 GB", "62 MB", "512 bytes": decimal units, as people read sizes.
std::string format_bytes(std::uint64_t bytes);

// When `need` bytes exceed memory_ceiling(): "<what> needs 1.2 GB; this machine has 0.8 GB".
std::optional<std::string> too_big(std::uint64_t need, const std::string& what);

}  // namespace strale::util
