// CSV as RFC 4180 writes it: fields with a comma, quote or line break are
// quoted, quotes doubled; rows end with CRLF. For the report's tables.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace nadir {

inline std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

inline std::string csv_row(const std::vector<std::string>& fields) {
  std::string row;
  for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + csv_field(fields[i]);
  return row + "\r\n";
}

}  // namespace nadir
