// SHA-256 and HMAC-SHA-256 over OpenSSL's EVP interfaces (see digest.h).
#include "db/digest.h"

#include <openssl/evp.h>
#include <openssl/hmac.h>

#include "engine/common/input_file.h"

namespace nadir {

Digest sha256(const std::uint8_t* bytes, std::size_t size) {
  Digest out{};
  unsigned int n = 0;
  // EVP_Digest (not the deprecated SHA256_* calls) is the OpenSSL 3 API. It
  // fails only on allocation failure; the zero digest then never matches.
  if (EVP_Digest(bytes, size, out.data(), &n, EVP_sha256(), nullptr) != 1 || n != out.size())
    out.fill(0);
  return out;
}

Digest sha256(std::string_view bytes) {
  return sha256(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

Digest hmac_sha256(std::string_view key, std::string_view bytes) {
  Digest out{};
  unsigned int n = 0;
  if (!HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()),
            reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), out.data(), &n) ||
      n != out.size())
    out.fill(0);
  return out;
}

std::string to_hex(const Digest& digest) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * digest.size());
  for (const std::uint8_t b : digest) {
    out.push_back(hex[b >> 4]);
    out.push_back(hex[b & 0xf]);
  }
  return out;
}

std::string ChainTagger::tag(std::string_view bytes) const {
  return to_hex(keyed() ? hmac_sha256(key_, bytes) : sha256(bytes));
}

std::string ChainTagger::key_id() const {
  return keyed() ? to_hex(hmac_sha256(key_, "nadir-archive-key-id-v1")) : std::string();
}

Expected<std::string> read_key_file(const std::string& path) {
  auto file = InputFile::open(path);
  if (!file) return file.error();
  auto bytes = file->read_all(path, 4096);
  if (!bytes) return bytes.error();
  if (bytes->size() < 16)
    return Error{path + ": key file too short (" + std::to_string(bytes->size()) +
                 " bytes; at least 16 bytes of secret, e.g. head -c 32 /dev/urandom > KEY)"};
  return std::move(bytes).value();
}

}  // namespace nadir
