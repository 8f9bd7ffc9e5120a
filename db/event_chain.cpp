// SHA-256 over the canonical encoding of an event (see event_chain.h).
#include "db/event_chain.h"

#include <openssl/evp.h>

#include <cstring>
#include <string>

namespace nadir {

namespace {

void append_u64(std::string& out, std::uint64_t value) {
  for (int shift = 56; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((value >> shift) & 0xffu));
}

void append_string(std::string& out, std::string_view text) {
  append_u64(out, text.size());
  out.append(text);
}

}  // namespace

std::string event_canonical_bytes(const EventHashInput& event) {
  std::string out;
  out.reserve(128 + event.text.size() + event.data_json.size());
  out.append("nadir-event-v1");
  out.append(event.prev_hash);
  append_u64(out, static_cast<std::uint64_t>(event.mission_id));
  append_u64(out, event.seq);
  std::uint64_t t_bits = 0;
  static_assert(sizeof(t_bits) == sizeof(event.t_s));
  std::memcpy(&t_bits, &event.t_s, sizeof(t_bits));
  append_u64(out, t_bits);
  append_string(out, event.wall_time_utc);
  append_string(out, event.kind);
  append_string(out, event.state);
  append_string(out, event.text);
  append_string(out, event.data_json);
  return out;
}

std::string event_hash(const EventHashInput& event) {
  const std::string bytes = event_canonical_bytes(event);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int digest_size = 0;
  // EVP_Digest (not the deprecated SHA256_* calls) is the OpenSSL 3 API.
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &digest_size, EVP_sha256(), nullptr) != 1)
    return std::string(64, '?');  // never matches a stored hash: reported as a break
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * digest_size);
  for (unsigned int i = 0; i < digest_size; ++i) {
    out.push_back(hex[digest[i] >> 4]);
    out.push_back(hex[digest[i] & 0xf]);
  }
  return out;
}

std::string chain_break_location(const ChainBreak& b) {
  std::string text;
  if (b.mission_id > 0) text += " in mission " + std::to_string(b.mission_id);
  if (b.event_id > 0)
    text += " at " + b.table + " row id " + std::to_string(b.event_id) + " (seq " +
            std::to_string(b.seq) + ")";
  else if (b.table == "missions")
    text += " (its missions row)";
  else if (!b.table.empty() && b.mission_id == 0)
    text += " (" + b.table + ")";
  return text;
}

}  // namespace nadir
