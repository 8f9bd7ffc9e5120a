// The streaming MAVLink 2 parser: finds frames in a byte stream (or in UDP
// datagrams), resynchronises after garbage, and drops — counting each —
// frames with a bad checksum, with incompatibility flags it does not
// support (signing), and frames cut short at the end of a datagram. Frames
// of message ids not in the table are passed on unverified (their sequence
// numbers still tell the link about loss) and counted.
#pragma once

#include <cstdint>
#include <vector>

#include "mission/mavlink/frame.h"

namespace nadir::mavlink {

struct ParserStats {
  std::uint64_t frames = 0;  // verified frames passed on
  std::uint64_t bad_checksum = 0;
  std::uint64_t unknown_message = 0;    // ids not in the table
  std::uint64_t truncated = 0;          // incomplete at the end of a datagram
  std::uint64_t unsupported_flags = 0;  // signed frames, unknown incompatibility flags
  std::uint64_t skipped_bytes = 0;      // bytes outside any frame
  std::uint64_t dropped() const {
    return bad_checksum + unknown_message + truncated + unsupported_flags;
  }
};

class Parser {
 public:
  // Appends the complete frames found in `data` to `out`; an incomplete one
  // waits for more bytes.
  void feed(const std::uint8_t* data, std::size_t size, std::vector<Frame>& out);
  // The datagram ended: what is left cannot complete. Frames later in the
  // left-over bytes are still found; the incomplete one is counted.
  void end_of_datagram(std::vector<Frame>& out);
  const ParserStats& stats() const { return stats_; }

 private:
  enum class Step { NeedMore, Consumed, Skip1 };
  Step try_frame(std::size_t at, std::vector<Frame>& out, std::size_t* consumed);
  void scan(std::vector<Frame>& out, bool final);

  std::vector<std::uint8_t> buffer_;
  ParserStats stats_;
};

}  // namespace nadir::mavlink
