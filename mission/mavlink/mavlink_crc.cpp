// CRC-16/MCRF4XX, one byte at a time (frames are short; no table needed).
#include "mission/mavlink/mavlink_crc.h"

namespace nadir::mavlink {

void Crc16::add(std::uint8_t byte) {
  std::uint8_t t = byte ^ std::uint8_t(crc_ & 0xFF);
  t ^= std::uint8_t(t << 4);
  crc_ = std::uint16_t((crc_ >> 8) ^ (std::uint16_t(t) << 8) ^ (std::uint16_t(t) << 3) ^
                       (std::uint16_t(t) >> 4));
}

void Crc16::add(const std::uint8_t* bytes, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) add(bytes[i]);
}

void Crc16::add(std::string_view text) {
  for (char c : text) add(std::uint8_t(c));
}

}  // namespace nadir::mavlink
