// libFuzzer target: the MAVLink 2 parser and the ground station's protocol
// on arbitrary bytes. Never crash; every verified frame decodes, re-encodes
// and decodes again to the same payload; the parser's counters account for
// every byte; the vehicle state stays finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "mission/mavlink/ground_link.h"
#include "mission/mavlink/messages.h"
#include "mission/mavlink/parser.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

using namespace nadir::mavlink;

// The frame's message, decoded and encoded again (nullopt: not one of ours).
std::optional<Payload> reencode(const Frame& f) {
  if (auto m = decode_heartbeat(f)) return encode(*m);
  if (auto m = decode_sys_status(f)) return encode(*m);
  if (auto m = decode_attitude(f)) return encode(*m);
  if (auto m = decode_local_position_ned(f)) return encode(*m);
  if (auto m = decode_global_position_int(f)) return encode(*m);
  if (auto m = decode_statustext(f)) return encode(*m);
  if (auto m = decode_command_long(f)) return encode(*m);
  if (auto m = decode_command_ack(f)) return encode(*m);
  if (auto m = decode_set_position_target_local_ned(f)) return encode(*m);
  if (auto m = decode_winch_status(f)) return encode(*m);
  if (auto m = decode_named_value_float(f)) return encode(*m);
  if (auto m = decode_debug_vect(f)) return encode(*m);
  if (auto m = decode_debug_float_array(f)) return encode(*m);
  if (auto m = decode_manual_control(f)) return encode(*m);
  return std::nullopt;
}

void check_round_trip(const Frame& f) {
  if (!f.verified) return;
  const auto once = reencode(f);
  if (!once) fail("a verified frame of a known id does not decode");
  std::vector<std::uint8_t> bytes;
  append_frame(bytes, *once, f.seq, f.sysid, f.compid);
  Parser again;
  std::vector<Frame> frames;
  again.feed(bytes.data(), bytes.size(), frames);
  again.end_of_datagram(frames);
  if (frames.size() != 1 || !frames[0].verified || frames[0].message_id != f.message_id)
    fail("a re-encoded frame does not parse back");
  const auto twice = reencode(frames[0]);
  if (!twice || twice->length != once->length ||
      std::memcmp(twice->bytes.data(), once->bytes.data(), once->length) != 0)
    fail("decode/encode is not stable");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte splits the rest into two "datagrams", so frames cut at a
  // datagram's end are exercised too.
  const std::size_t cut = size ? (data[0] * (size - 1)) / 255 + 1 : 0;
  Parser parser;
  std::vector<Frame> frames;
  if (size > 1) {
    parser.feed(data + 1, cut - 1, frames);
    parser.end_of_datagram(frames);
    parser.feed(data + cut, size - cut, frames);
    parser.end_of_datagram(frames);
  }
  const ParserStats& s = parser.stats();
  std::size_t framed = 0;
  for (const Frame& f : frames) {
    framed += kHeaderLength + f.payload.size() + kChecksumLength;
    if (f.payload.size() > 255) fail("payload longer than the length byte allows");
    check_round_trip(f);
  }
  if (s.frames + s.unknown_message != frames.size()) fail("frame counters do not add up");
  // Every byte fed is skipped or inside a frame (signed frames are consumed
  // without being passed on, hence <=).
  if (framed + s.skipped_bytes > (size ? size - 1 : 0)) fail("more bytes accounted for than fed");

  GroundLink link;
  if (size > 1) {
    link.on_datagram(data + 1, size - 1, 0.5);
    link.tick(1.0);
    link.command_yaw(45, 1.0);
    link.command_lower(true, 1.0);
    link.command_offset(0.2, 0.1, 1.0);
    link.tick(2.0);
  }
  const nadir::VehicleState v = link.state(2.0);
  const nadir::VehiclePoseRecord& p = v.pose;
  for (double x :
       {p.east_m, p.north_m, p.altitude_m, p.yaw_deg, p.roll_deg, p.pitch_deg, p.tether_m})
    if (!std::isfinite(x)) fail("a non-finite value reached the vehicle state");
  link.take_outgoing();
  link.take_events();
  return 0;
}
