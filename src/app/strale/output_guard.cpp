#include "app/strale/output_guard.h"

#include <filesystem>

namespace strale::app {

namespace fs = std::filesystem;

namespace {

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca == cb;
}

}  // namespace

std::optional<std::string> output_overwrites(const std::string& output,
                                             const std::vector<std::string>& inputs) {
  if (output == "-") return std::nullopt;
  for (const auto& in : inputs)
    if (!in.empty() && same_file(output, in)) return in;
  return std::nullopt;
}

std::optional<std::string> output_folder_problem(const std::string& output) {
  if (output == "-") return std::nullopt;
  std::error_code ec;
  if (fs::is_directory(output, ec)) return "'" + output + "' is a folder";
  fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) return std::nullopt;
  if (!fs::exists(dir, ec)) return "the folder '" + dir.string() + "' does not exist";
  if (!fs::is_directory(dir, ec)) return "'" + dir.string() + "' is not a folder";
  return std::nullopt;
}

}  // namespace strale::app
