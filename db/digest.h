// SHA-256 (FIPS 180-4) and HMAC-SHA-256 (RFC 2104) for the archive's tamper
// evidence, through OpenSSL's libcrypto (already the chain's dependency:
// an audited implementation beats a hand-written one for a security claim).
// Tested against the FIPS 180-2 examples and the RFC 4231 vectors.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/common/expected.h"

namespace nadir {

using Digest = std::array<std::uint8_t, 32>;

Digest sha256(std::string_view bytes);
Digest sha256(const std::uint8_t* bytes, std::size_t size);
Digest hmac_sha256(std::string_view key, std::string_view bytes);

// 64 lowercase hex digits.
std::string to_hex(const Digest& digest);

// The archive's tag over a record's canonical bytes: HMAC-SHA-256 with the
// key when there is one, plain SHA-256 when not (then the chain only shows
// accidental or naive edits: anyone can recompute it).
class ChainTagger {
 public:
  ChainTagger() = default;
  explicit ChainTagger(std::string key) : key_(std::move(key)) {}
  bool keyed() const { return !key_.empty(); }
  std::string tag(std::string_view bytes) const;
  // What the archive stores to recognise its key without revealing it:
  // HMAC(key, "nadir-archive-key-id-v1"); "" without a key.
  std::string key_id() const;

 private:
  std::string key_;
};

// Reads a key file: 16 bytes to 4 KiB of secret (a trailing newline is part
// of it only if written so: the bytes are used as they are). Errors name
// the file.
Expected<std::string> read_key_file(const std::string& path);

}  // namespace nadir
