// Text that is safe to print on one terminal line or to put in JSON, whatever
// bytes a file name holds: invalid UTF-8 and control characters (newlines,
// escape sequences) become \xNN.
#pragma once

#include <string>
#include <string_view>

namespace nadir {

std::string printable_text(std::string_view text);

}  // namespace nadir
