// Framed files (checkpoints): whatever is wrong with one is found before its payload is trusted, and
// refused as bad input naming the file and what is wrong.
#include "io/config_error.hpp"
#include "io/framed_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;
constexpr io::FrameKind kKind{"SFRDEMTS", 3, "test file"};

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sfrdem-framed-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The reason a read gives, or "" when it reads.
std::string refusal(const std::string& path, const io::FrameKind& kind = kKind) {
  try {
    io::read_framed(path, kind);
    return "";
  } catch (const io::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
}

const std::string kPayload = std::string("state of a run\0with a zero byte", 31) + std::string(200, 'x');

TEST(FramedFile, PayloadComesBackWhole) {
  const std::string path = scratch("whole.bin");
  io::write_framed(path, kKind, kPayload);
  EXPECT_EQ(io::read_framed(path, kKind), kPayload);
  io::write_framed(path, kKind, "");
  EXPECT_EQ(io::read_framed(path, kKind), "");
}

TEST(FramedFile, EveryFlippedBitIsFound) {
  const std::string path = scratch("flipped.bin");
  io::write_framed(path, kKind, kPayload);
  const std::string good = bytes_of(path);
  // CRC-32 finds every single-bit error; the header's bits are caught as another tag, version or length.
  for (std::size_t byte = 0; byte < good.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = good;
      bad[byte] = static_cast<char>(bad[byte] ^ (1 << bit));
      put(path, bad);
      ASSERT_NE(refusal(path), "") << "byte " << byte << " bit " << bit;
    }
}

TEST(FramedFile, TruncatedLongForeignAndOtherVersionsAreRefusedWithTheReason) {
  const std::string path = scratch("damaged.bin");
  io::write_framed(path, kKind, kPayload);
  const std::string good = bytes_of(path);
  for (std::size_t length = 0; length < good.size(); ++length) {
    put(path, good.substr(0, length));
    const std::string why = refusal(path);
    EXPECT_TRUE(why.find("truncated") != std::string::npos || why.find("tag") != std::string::npos)
        << length << ": " << why;
  }
  put(path, good + "extra");
  EXPECT_NE(refusal(path).find("unexpected bytes"), std::string::npos);
  put(path, good);
  EXPECT_NE(refusal(path, {"SFRDEMXX", 3, "other file"}).find("not an sfrdem other file"), std::string::npos);
  EXPECT_NE(refusal(path, {"SFRDEMTS", 4, "test file"}).find("format version 3; this build reads version 4"),
            std::string::npos);
  EXPECT_NE(refusal(scratch("missing.bin")).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace sfrdem::testing
