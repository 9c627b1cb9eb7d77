#pragma once
// CRC-32 (zlib's, the polynomial of gzip and PNG) of a byte range: the checksum every binary file
// sfrdem writes carries, so that a flipped bit is found before the file is trusted.
#include <cstddef>
#include <cstdint>

namespace sfrdem::io {

std::uint32_t crc32_of(const char* data, std::size_t length);

}  // namespace sfrdem::io
