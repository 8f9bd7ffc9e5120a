// SHA-256 and HMAC-SHA-256 against the published vectors: FIPS 180-2's
// examples (appendix B) and RFC 4231's test cases 1, 2 and 6.
#include <gtest/gtest.h>

#include "db/digest.h"

namespace nadir {
namespace {

TEST(Digest, Sha256MatchesFips180Examples) {
  EXPECT_EQ(to_hex(sha256("abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(to_hex(sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(to_hex(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(to_hex(sha256(std::string(1000000, 'a'))),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Digest, HmacSha256MatchesRfc4231) {
  EXPECT_EQ(to_hex(hmac_sha256(std::string(20, '\x0b'), "Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(to_hex(hmac_sha256("Jefe", "what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  EXPECT_EQ(to_hex(hmac_sha256(std::string(131, '\xaa'),
                               "Test Using Larger Than Block-Size Key - Hash Key First")),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
}

TEST(Digest, TheTaggerIsKeyedOnlyWithAKey) {
  const ChainTagger plain, keyed("0123456789abcdef"), other("0123456789abcdeF");
  EXPECT_EQ(plain.tag("x"), to_hex(sha256("x")));
  EXPECT_EQ(keyed.tag("x"), to_hex(hmac_sha256("0123456789abcdef", "x")));
  EXPECT_NE(keyed.tag("x"), other.tag("x"));
  EXPECT_EQ(plain.key_id(), "");
  EXPECT_EQ(keyed.key_id().size(), 64u);
  EXPECT_NE(keyed.key_id(), other.key_id());
}

}  // namespace
}  // namespace nadir
