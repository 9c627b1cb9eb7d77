#include "io/checksum.hpp"

#include <zlib.h>

#include <algorithm>

namespace sfrdem::io {

std::uint32_t crc32_of(const char* data, std::size_t length) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* bytes = reinterpret_cast<const Bytef*>(data);
  // zlib takes uInt lengths: feed large files in pieces.
  for (std::size_t done = 0; done < length;) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(length - done, std::size_t{1} << 30));
    crc = crc32(crc, bytes + done, piece);
    done += piece;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace sfrdem::io
