// A message payload written and read by field name through the message
// table, so every message's layout comes from its one definition. Numbers
// pass as doubles (exact for every integer type used here but uint64 beyond
// 2^53); out-of-range values saturate. A name that is not a field of the
// message, or of another type, is a programming error (std::logic_error).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "mission/mavlink/message_table.h"

namespace nadir::mavlink {

struct Payload {
  std::uint32_t message_id = 0;
  std::array<std::uint8_t, 255> bytes{};  // zero beyond `length`
  std::size_t length = 0;                 // the message's full length (before truncation)
};

class PayloadWriter {
 public:
  explicit PayloadWriter(std::uint32_t message_id);
  PayloadWriter& set(std::string_view field, double value);
  PayloadWriter& set_element(std::string_view field, std::size_t index, double value);
  PayloadWriter& set_u64(std::string_view field, std::uint64_t value);     // exact
  PayloadWriter& set_text(std::string_view field, std::string_view text);  // truncated to fit
  const Payload& payload() const { return payload_; }

 private:
  const MessageDef& message_;
  Payload payload_;
};

class PayloadReader {
 public:
  // `bytes` may be shorter than the message (MAVLink 2 truncation): the
  // missing bytes read as zero. Extra bytes are ignored.
  PayloadReader(std::uint32_t message_id, const std::uint8_t* bytes, std::size_t size);
  double get(std::string_view field) const;
  double get_element(std::string_view field, std::size_t index) const;
  std::uint64_t get_u64(std::string_view field) const;  // exact
  std::string get_text(std::string_view field) const;   // up to the first NUL

 private:
  const MessageDef& message_;
  std::array<std::uint8_t, 255> bytes_{};
};

}  // namespace nadir::mavlink
