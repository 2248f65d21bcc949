// SHA-256 against the FIPS 180-2 test vectors, and streaming equals one shot.

#include <gtest/gtest.h>

#include "TestUtil.h"
#include "store/Sha256.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(Sha256::of(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256::of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256::of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, StreamingAndFileEqualOneShot) {
  const std::string text(200000, 'x');
  Sha256 h;
  for (std::size_t k = 0; k < text.size(); k += 777) h.update(text.substr(k, 777));
  EXPECT_EQ(h.hex_digest(), Sha256::of(text));
  test::TempDir dir;
  test::write_file(dir / "f", text);
  EXPECT_EQ(Sha256::of_file(dir / "f"), Sha256::of(text));
  EXPECT_THROW(Sha256::of_file(dir / "missing"), std::runtime_error);
}

TEST(Sha256, HexShape) {
  EXPECT_TRUE(is_sha256_hex(Sha256::of("a")));
  EXPECT_FALSE(is_sha256_hex("abc"));
  EXPECT_FALSE(is_sha256_hex(std::string(64, 'G')));
}

}  // namespace
}  // namespace fj::store
