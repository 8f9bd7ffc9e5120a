// Helpers for the MAVLink tests: frame a payload, parse a byte string.
#pragma once

#include <vector>

#include "mission/mavlink/frame.h"
#include "mission/mavlink/parser.h"

namespace nadir::mavlink::testing {

inline std::vector<std::uint8_t> framed(const Payload& p, std::uint8_t seq = 7,
                                        std::uint8_t sysid = 1, std::uint8_t compid = 1) {
  std::vector<std::uint8_t> out;
  append_frame(out, p, seq, sysid, compid);
  return out;
}

// Parses `bytes` as one datagram.
inline std::vector<Frame> parse_datagram(Parser& parser, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> frames;
  parser.feed(bytes.data(), bytes.size(), frames);
  parser.end_of_datagram(frames);
  return frames;
}

// Encodes, frames, parses and returns the one frame (or an empty frame).
inline Frame through_the_wire(const Payload& p) {
  Parser parser;
  auto frames = parse_datagram(parser, framed(p));
  return frames.size() == 1 ? frames[0] : Frame{};
}

}  // namespace nadir::mavlink::testing
