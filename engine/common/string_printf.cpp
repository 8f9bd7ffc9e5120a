// string_printf: one vsnprintf into a stack buffer, a second only for longer text.
#include "engine/common/string_printf.h"

#include <cstdio>

namespace nadir {

std::string string_vprintf(const char* format, va_list args) {
  char small[256];
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(small, sizeof small, format, args);
  std::string out;
  if (n < 0) {
    va_end(again);
    return out;
  }
  if (std::size_t(n) < sizeof small) {
    out.assign(small, std::size_t(n));
  } else {
    out.resize(std::size_t(n) + 1);
    std::vsnprintf(out.data(), out.size(), format, again);
    out.resize(std::size_t(n));
  }
  va_end(again);
  return out;
}

std::string string_printf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::string out = string_vprintf(format, args);
  va_end(args);
  return out;
}

}  // namespace nadir
