// printf-style text for the mission's log and guidance lines: numbers only
// (up to four, as doubles), at most 199 characters.
#pragma once

#include <cstdio>
#include <string>

namespace nadir {

inline std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char text[200];
  std::snprintf(text, sizeof text, fmt, a, b, c, d);
  return text;
}

}  // namespace nadir
