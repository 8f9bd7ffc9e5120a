// The streaming parser: resynchronises after garbage; drops and counts bad
// checksums, unknown ids, truncated frames and unsupported flags; finds
// frames split across reads.
#include <gtest/gtest.h>

#include <random>

#include "mission/mavlink/mavlink_crc.h"
#include "mission/mavlink/messages.h"
#include "tests/mavlink/mavlink_test_util.h"

namespace nadir::mavlink {
namespace {

using testing::framed;
using testing::parse_datagram;

std::vector<std::uint8_t> heartbeat_frame(std::uint8_t seq) {
  Heartbeat h;
  h.type = 2;
  h.autopilot = 3;
  h.custom_mode = 4;
  return framed(encode(h), seq);
}

void append(std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

TEST(Parser, FindsConsecutiveFramesInOneDatagram) {
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 5; ++i) append(bytes, heartbeat_frame(std::uint8_t(i)));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(frames[i].seq, i);
  EXPECT_EQ(parser.stats().frames, 5u);
  EXPECT_EQ(parser.stats().dropped(), 0u);
  EXPECT_EQ(parser.stats().skipped_bytes, 0u);
}

TEST(Parser, ResynchronisesAfterGarbage) {
  std::vector<std::uint8_t> bytes = {0x00, 0x13, 0xFD, 0xFD, 0x02, 0xAA};  // magic bytes too
  append(bytes, heartbeat_frame(1));
  append(bytes, {0x55, 0x66, 0xFD});
  append(bytes, heartbeat_frame(2));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].seq, 1);
  EXPECT_EQ(frames[1].seq, 2);
  EXPECT_GE(parser.stats().skipped_bytes, 9u);
}

TEST(Parser, DropsAndCountsABadChecksumAndKeepsTheNextFrame) {
  std::vector<std::uint8_t> bad = heartbeat_frame(1);
  bad[12] ^= 0x40;  // a payload bit flipped in transit
  std::vector<std::uint8_t> bytes = bad;
  append(bytes, heartbeat_frame(2));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 2);
  EXPECT_EQ(parser.stats().bad_checksum, 1u);
}

TEST(Parser, ACorruptedLengthDoesNotSwallowTheNextFrame) {
  std::vector<std::uint8_t> bad = heartbeat_frame(1);
  bad[1] = 40;  // claims a longer payload, overlapping the next frame
  std::vector<std::uint8_t> bytes = bad;
  append(bytes, heartbeat_frame(2));
  append(bytes, heartbeat_frame(3));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].seq, 2);
  EXPECT_EQ(parser.stats().bad_checksum, 1u);
}

TEST(Parser, PassesUnknownIdsUnverifiedAndCountsThem) {
  // A message this table does not have (id 74, VFR_HUD): framed by hand.
  std::vector<std::uint8_t> unknown = {0xFD, 3, 0, 0, 9, 1, 1, 74, 0, 0, 1, 2, 3};
  Crc16 crc;
  crc.add(unknown.data() + 1, unknown.size() - 1);
  crc.add(20);  // VFR_HUD's CRC_EXTRA: well formed, just not ours
  unknown.push_back(std::uint8_t(crc.value()));
  unknown.push_back(std::uint8_t(crc.value() >> 8));
  std::vector<std::uint8_t> bytes = unknown;
  append(bytes, heartbeat_frame(10));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FALSE(frames[0].verified);
  EXPECT_EQ(frames[0].message_id, 74u);
  EXPECT_EQ(frames[0].seq, 9);  // still tells the link about sequence gaps
  EXPECT_TRUE(frames[1].verified);
  EXPECT_EQ(parser.stats().unknown_message, 1u);
  EXPECT_EQ(parser.stats().frames, 1u);
  EXPECT_FALSE(decode_heartbeat(frames[0]));
}

TEST(Parser, CountsAFrameCutShortAtTheEndOfADatagram) {
  std::vector<std::uint8_t> bytes = heartbeat_frame(1);
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 4);
  Parser parser;
  EXPECT_TRUE(parse_datagram(parser, cut).empty());
  EXPECT_EQ(parser.stats().truncated, 1u);
  // The next datagram starts clean.
  EXPECT_EQ(parse_datagram(parser, heartbeat_frame(2)).size(), 1u);
  EXPECT_EQ(parser.stats().truncated, 1u);
}

TEST(Parser, FindsAFrameAfterAnIncompleteOneInTheSameDatagram) {
  std::vector<std::uint8_t> bytes = {0xFD, 200, 0, 0};  // a header promising 200 bytes
  append(bytes, heartbeat_frame(5));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 5);
  EXPECT_EQ(parser.stats().truncated, 1u);
}

TEST(Parser, ReassemblesAFrameSplitAcrossReads) {
  const std::vector<std::uint8_t> bytes = heartbeat_frame(3);
  Parser parser;
  std::vector<Frame> frames;
  for (std::uint8_t b : bytes) parser.feed(&b, 1, frames);  // a serial line, byte by byte
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 3);
}

TEST(Parser, DropsSignedFramesAndUnknownIncompatibilityFlags) {
  std::vector<std::uint8_t> signed_frame = heartbeat_frame(1);
  signed_frame[2] = kIncompatSigned;
  // Recompute the checksum over the changed header, then add a signature.
  Crc16 crc;
  crc.add(signed_frame.data() + 1, signed_frame.size() - 3);
  crc.add(find_message(kMsgHeartbeat)->crc_extra);
  signed_frame[signed_frame.size() - 2] = std::uint8_t(crc.value());
  signed_frame[signed_frame.size() - 1] = std::uint8_t(crc.value() >> 8);
  signed_frame.insert(signed_frame.end(), kSignatureLength, 0x5A);
  std::vector<std::uint8_t> odd_flags = heartbeat_frame(2);
  odd_flags[2] = 0x04;
  std::vector<std::uint8_t> bytes = signed_frame;
  append(bytes, odd_flags);
  append(bytes, heartbeat_frame(3));
  Parser parser;
  const auto frames = parse_datagram(parser, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 3);
  EXPECT_EQ(parser.stats().unsupported_flags, 2u);
}

TEST(Parser, AcceptsALongerPayloadFromANewerDefinition) {
  // A sender with more extension fields than ours: the extra bytes are not
  // in the CRC_EXTRA, so the frame verifies and the known fields decode.
  Heartbeat h;
  h.custom_mode = 4;
  Payload p = encode(h);
  p.length = 12;
  p.bytes[11] = 9;
  Parser parser;
  const auto frames = parse_datagram(parser, framed(p));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(decode_heartbeat(frames[0])->custom_mode, 4u);
}

TEST(Parser, SurvivesRandomNoiseAroundFrames) {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> bytes;
  int sent = 0;
  for (int i = 0; i < 200; ++i) {
    const int noise = int(rng() % 40);
    for (int k = 0; k < noise; ++k) bytes.push_back(std::uint8_t(rng()));
    append(bytes, heartbeat_frame(std::uint8_t(i)));
    ++sent;
  }
  Parser parser;
  std::vector<Frame> frames;
  // In chunks of random size, as a stream.
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 1 + rng() % 64);
    parser.feed(bytes.data() + at, n, frames);
    at += n;
  }
  parser.end_of_datagram(frames);
  int good = 0;
  for (const Frame& f : frames) good += f.verified && f.message_id == kMsgHeartbeat;
  // A random 0xFD followed by a plausible header can hide a frame behind a
  // bogus length only until its checksum fails; almost all frames survive.
  EXPECT_GE(good, sent - 2);
  EXPECT_LE(good, sent);
}

}  // namespace
}  // namespace nadir::mavlink
