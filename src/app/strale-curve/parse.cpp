#include "app/strale-curve/parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace strale::curve_tool {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\n");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return out;
}

double number(const std::string& raw, const std::string& where) {
  const std::string t = trim(raw);
  if (t.empty()) throw std::runtime_error(where + ": empty number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size())
    throw std::runtime_error(where + ": '" + t + "' is not a number");
  if (errno == ERANGE || !std::isfinite(v))
    throw std::runtime_error(where + ": '" + t + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<math::Vec3> parse_points(const std::string& text, const std::string& option) {
  std::vector<math::Vec3> out;
  if (trim(text).empty()) throw std::runtime_error(option + ": no points given");
  const auto items = split(text, ';');
  for (size_t i = 0; i < items.size(); ++i) {
    if (trim(items[i]).empty() && i + 1 == items.size() && i > 0) break;  // trailing ';'
    const std::string where = option + ": point " + std::to_string(i + 1);
    const auto c = split(items[i], ',');
    if (c.size() < 2 || c.size() > 3)
      throw std::runtime_error(where + " ('" + trim(items[i]) + "') needs 2 or 3 coordinates");
    out.push_back(
        {number(c[0], where), number(c[1], where), c.size() == 3 ? number(c[2], where) : 0});
  }
  return out;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (trim(text).empty()) throw std::runtime_error(option + ": no values given");
  const auto items = split(text, ',');
  for (size_t i = 0; i < items.size(); ++i)
    out.push_back(number(items[i], option + ": value " + std::to_string(i + 1)));
  return out;
}

}  // namespace strale::curve_tool
