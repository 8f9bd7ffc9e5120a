// Frame search: a frame starts at a magic byte; its length byte says where
// it ends; the checksum decides. A bad checksum skips only the magic byte,
// since the length itself may be what was corrupted.
#include "mission/mavlink/parser.h"

#include "mission/mavlink/mavlink_crc.h"

namespace nadir::mavlink {

void Parser::feed(const std::uint8_t* data, std::size_t size, std::vector<Frame>& out) {
  buffer_.insert(buffer_.end(), data, data + size);
  scan(out, false);
}

void Parser::end_of_datagram(std::vector<Frame>& out) { scan(out, true); }

Parser::Step Parser::try_frame(std::size_t at, std::vector<Frame>& out, std::size_t* consumed) {
  const std::uint8_t* b = buffer_.data() + at;
  const std::size_t available = buffer_.size() - at;
  if (available < kHeaderLength) return Step::NeedMore;
  const std::size_t length = b[1];
  const std::uint8_t incompat = b[2];
  if (incompat & ~kIncompatSigned) {  // a format this parser does not know
    ++stats_.unsupported_flags;
    return Step::Skip1;
  }
  const std::size_t total = kHeaderLength + length + kChecksumLength +
                            ((incompat & kIncompatSigned) ? kSignatureLength : 0);
  if (available < total) return Step::NeedMore;
  *consumed = total;

  Frame f;
  f.incompat_flags = incompat;
  f.compat_flags = b[3];
  f.seq = b[4];
  f.sysid = b[5];
  f.compid = b[6];
  f.message_id = std::uint32_t(b[7]) | std::uint32_t(b[8]) << 8 | std::uint32_t(b[9]) << 16;
  f.payload.assign(b + kHeaderLength, b + kHeaderLength + length);
  const MessageDef* def = find_message(f.message_id);
  if (!def) {
    ++stats_.unknown_message;
    f.verified = false;
    out.push_back(std::move(f));
    return Step::Consumed;
  }
  Crc16 crc;
  crc.add(b + 1, kHeaderLength - 1 + length);
  crc.add(def->crc_extra);
  const std::uint16_t sent =
      std::uint16_t(b[kHeaderLength + length] | b[kHeaderLength + length + 1] << 8);
  if (crc.value() != sent) {
    ++stats_.bad_checksum;
    return Step::Skip1;
  }
  if (incompat & kIncompatSigned) {  // well formed, but its signature cannot be checked here
    ++stats_.unsupported_flags;
    return Step::Consumed;
  }
  ++stats_.frames;
  out.push_back(std::move(f));
  return Step::Consumed;
}

void Parser::scan(std::vector<Frame>& out, bool final) {
  std::size_t at = 0;
  while (at < buffer_.size()) {
    if (buffer_[at] != kMagicV2) {
      ++stats_.skipped_bytes;
      ++at;
      continue;
    }
    std::size_t consumed = 0;
    const Step step = try_frame(at, out, &consumed);
    if (step == Step::Consumed) {
      at += consumed;
    } else if (step == Step::Skip1) {
      ++stats_.skipped_bytes;
      ++at;
    } else if (final) {  // cannot complete: count it, look further in
      ++stats_.truncated;
      ++stats_.skipped_bytes;
      ++at;
    } else {
      break;  // wait for more bytes
    }
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + long(at));
}

}  // namespace nadir::mavlink
