// Numeric flag validators: parse the text as CLI11 will, then check it.
#include "app/cli/flag_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace nadir::cli {
namespace {

std::string number_text(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

bool parse_double(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace

CLI::Validator finite_in(double lo, double hi) {
  const std::string range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v)) return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || v > hi) return text + " is outside " + range;
        return {};
      },
      "NUMBER in " + range);
}

CLI::Validator positive_up_to(double hi) {
  const std::string range = "(0, " + number_text(hi) + "]";
  return CLI::Validator(
      [hi, range](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v)) return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (!(v > 0) || v > hi) return text + " is outside " + range;
        return {};
      },
      "NUMBER in " + range);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || !end || *end != '\0') return "'" + text + "' is not an integer";
        if (errno == ERANGE || v < lo || v > hi) return text + " is outside " + range;
        return {};
      },
      "INTEGER in " + range);
}

CLI::Validator unsigned_up_to(unsigned long long max) {
  const std::string range = "0.." + std::to_string(max);
  return CLI::Validator(
      [max, range](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return "'" + text + "' is not a non-negative integer";
        errno = 0;
        const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
        if (errno == ERANGE || v > max) return text + " is outside " + range;
        return {};
      },
      "INTEGER in " + range);
}

}  // namespace nadir::cli
