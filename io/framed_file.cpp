#include "io/framed_file.hpp"

#include "io/atomic_file.hpp"
#include "io/checksum.hpp"
#include "io/config_error.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>

namespace sfrdem::io {

namespace {

constexpr std::size_t kTagBytes = 8;
constexpr std::size_t kHeaderBytes = kTagBytes + 4 + 8;  // tag, version, payload length
constexpr std::size_t kChecksumBytes = 4;

void put_le(std::ostream& out, std::uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) out.put(static_cast<char>((v >> (8 * k)) & 0xffu));
}

std::uint64_t get_le(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t v = 0;
  for (int k = 0; k < count; ++k) v |= std::uint64_t{static_cast<unsigned char>(bytes[at + k])} << (8 * k);
  return v;
}

}  // namespace

void write_framed(const std::string& path, const FrameKind& kind, const std::string& payload) {
  write_atomically(
      path,
      [&](std::ostream& out) {
        out.write(kind.tag, kTagBytes);
        put_le(out, kind.version, 4);
        put_le(out, payload.size(), 8);
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        put_le(out, crc32_of(payload.data(), payload.size()), 4);
      },
      /*binary=*/true);
}

std::string read_framed(const std::string& path, const FrameKind& kind) {
  const std::string what = std::string("the ") + kind.name;
  auto fail = [&](const std::string& reason) { throw ConfigError(path, "", reason); };
  std::string bytes;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) fail("cannot open " + what);
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) fail("read error in " + what);
  }
  if (bytes.size() < kTagBytes || std::memcmp(bytes.data(), kind.tag, kTagBytes) != 0)
    fail(std::string("is not an sfrdem ") + kind.name + " (wrong or missing tag)");
  if (bytes.size() < kHeaderBytes)
    fail("is truncated (" + std::to_string(bytes.size()) + " bytes, shorter than its header)");
  if (const auto version = get_le(bytes, kTagBytes, 4); version != kind.version)
    fail("has " + std::string(kind.name) + " format version " + std::to_string(version) + "; this build reads version " +
         std::to_string(kind.version));
  const std::uint64_t length = get_le(bytes, kTagBytes + 4, 8);
  const std::size_t body = bytes.size() - kHeaderBytes;
  if (body < kChecksumBytes || length > body - kChecksumBytes)
    fail("is truncated (" + std::to_string(bytes.size()) + " bytes; its header promises " +
         std::to_string(kHeaderBytes + length + kChecksumBytes) + ")");
  if (length < body - kChecksumBytes)
    fail("has " + std::to_string(body - kChecksumBytes - length) + " unexpected bytes after its payload");
  const auto stored = static_cast<std::uint32_t>(get_le(bytes, kHeaderBytes + length, 4));
  if (stored != crc32_of(bytes.data() + kHeaderBytes, length)) fail("is corrupt (checksum mismatch)");
  bytes.resize(kHeaderBytes + length);
  return bytes.substr(kHeaderBytes);
}

}  // namespace sfrdem::io
