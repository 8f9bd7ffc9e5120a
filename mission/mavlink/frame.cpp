// Serialising MAVLink 2 frames.
#include "mission/mavlink/frame.h"

#include "mission/mavlink/mavlink_crc.h"

namespace nadir::mavlink {

std::size_t truncated_length(const Payload& payload) {
  std::size_t n = payload.length;
  while (n > 1 && payload.bytes[n - 1] == 0) --n;  // the first byte always stays
  return n;
}

void append_frame(std::vector<std::uint8_t>& out, const Payload& payload, std::uint8_t seq,
                  std::uint8_t sysid, std::uint8_t compid) {
  const MessageDef* def = find_message(payload.message_id);
  const std::size_t n = truncated_length(payload);
  const std::size_t start = out.size();
  out.push_back(kMagicV2);
  out.push_back(std::uint8_t(n));
  out.push_back(0);  // incompat_flags: unsigned
  out.push_back(0);  // compat_flags
  out.push_back(seq);
  out.push_back(sysid);
  out.push_back(compid);
  out.push_back(std::uint8_t(payload.message_id));
  out.push_back(std::uint8_t(payload.message_id >> 8));
  out.push_back(std::uint8_t(payload.message_id >> 16));
  out.insert(out.end(), payload.bytes.begin(), payload.bytes.begin() + long(n));
  Crc16 crc;
  crc.add(out.data() + start + 1, out.size() - start - 1);
  crc.add(def ? def->crc_extra : 0);
  out.push_back(std::uint8_t(crc.value()));
  out.push_back(std::uint8_t(crc.value() >> 8));
}

}  // namespace nadir::mavlink
