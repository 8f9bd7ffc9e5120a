// printf into a std::string of whatever length the text needs.
#pragma once

#include <cstdarg>
#include <string>

namespace nadir {

std::string string_printf(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string string_vprintf(const char* format, va_list args);

}  // namespace nadir
