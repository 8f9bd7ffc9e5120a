// MAVLink 2 frames: the header (magic 0xFD, payload length, incompatibility
// and compatibility flags, sequence number, system and component id, 24-bit
// message id), the payload with its trailing zero bytes truncated, and the
// CRC-16/MCRF4XX checksum seeded with the message's CRC_EXTRA.
#pragma once

#include <cstdint>
#include <vector>

#include "mission/mavlink/payload.h"

namespace nadir::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kIncompatSigned = 0x01;  // a 13-byte signature follows
inline constexpr std::size_t kHeaderLength = 10;       // magic .. message id
inline constexpr std::size_t kChecksumLength = 2;
inline constexpr std::size_t kSignatureLength = 13;

struct Frame {
  std::uint8_t incompat_flags = 0, compat_flags = 0;
  std::uint8_t seq = 0;
  std::uint8_t sysid = 0, compid = 0;  // the sender
  std::uint32_t message_id = 0;
  std::vector<std::uint8_t> payload;  // as received: may be truncated
  // False for a message id not in the table: its checksum cannot be checked
  // (no CRC_EXTRA), so only its sequence number is of any use.
  bool verified = true;
};

// The payload's length once trailing zeros are removed (never below 1).
std::size_t truncated_length(const Payload& payload);

// Appends one frame carrying `payload` to `out`.
void append_frame(std::vector<std::uint8_t>& out, const Payload& payload, std::uint8_t seq,
                  std::uint8_t sysid, std::uint8_t compid);

// A sender's identity and its running sequence number.
class FrameEncoder {
 public:
  FrameEncoder(std::uint8_t sysid, std::uint8_t compid) : sysid_(sysid), compid_(compid) {}
  void append(std::vector<std::uint8_t>& out, const Payload& payload) {
    append_frame(out, payload, seq_++, sysid_, compid_);
  }
  std::uint8_t sysid() const { return sysid_; }
  std::uint8_t compid() const { return compid_; }

 private:
  std::uint8_t sysid_, compid_;
  std::uint8_t seq_ = 0;
};

}  // namespace nadir::mavlink
