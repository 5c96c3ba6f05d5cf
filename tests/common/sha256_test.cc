#include "common/sha256.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/error.h"
#include "tests/temp_dir.h"

namespace locobench {
namespace {

// FIPS 180-2, appendix B: the one- and two-block examples; and the empty message.
TEST(Sha256, MatchesTheStandardsTestVectors) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, OfAFileEqualsOfItsBytesAcrossReadChunks) {
  const auto dir = testing::UniqueTempDir("sha256");
  std::string bytes(200000, '\0');  // spans several 64 KiB reads
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7 % 251);
  std::ofstream(dir / "f.bin", std::ios::binary) << bytes;
  EXPECT_EQ(FileSha256Hex((dir / "f.bin").string()), Sha256Hex(bytes));
  EXPECT_THROW(FileSha256Hex((dir / "missing").string()), InputError);
}

}  // namespace
}  // namespace locobench
