// The MAVLink checksum: CRC-16/MCRF4XX (the "X.25" accumulator of the
// MAVLink specification: polynomial 0x1021 reflected, initial 0xFFFF, no
// final inversion), over the frame after its magic byte, followed by the
// message's CRC_EXTRA byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nadir::mavlink {

class Crc16 {
 public:
  void add(std::uint8_t byte);
  void add(const std::uint8_t* bytes, std::size_t size);
  void add(std::string_view text);
  std::uint16_t value() const { return crc_; }

 private:
  std::uint16_t crc_ = 0xFFFF;
};

}  // namespace nadir::mavlink
