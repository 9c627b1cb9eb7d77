#include "io/gzip.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace sfrdem::io {

std::string gzip(const std::string& data) {
  z_stream z{};
  // windowBits 15 + 16: a gzip header and trailer instead of zlib's; level 1 since dumps are many
  // and large (their text compresses about 3x already at the fastest level).
  if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib could not start a gzip stream");
  // zlib counts in 32 bits: the input goes in slices, the output comes in pieces.
  constexpr std::size_t kSlice = std::size_t{1} << 30;
  std::string out, piece(std::size_t{1} << 20, '\0');
  const char* in = data.data();
  std::size_t left = data.size();
  int flush = Z_NO_FLUSH;
  do {
    const std::size_t take = std::min(left, kSlice);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in));
    z.avail_in = static_cast<uInt>(take);
    in += take;
    left -= take;
    flush = left == 0 ? Z_FINISH : Z_NO_FLUSH;
    do {
      z.next_out = reinterpret_cast<Bytef*>(piece.data());
      z.avail_out = static_cast<uInt>(piece.size());
      if (deflate(&z, flush) == Z_STREAM_ERROR) {
        deflateEnd(&z);
        throw std::runtime_error("zlib could not gzip the data");
      }
      out.append(piece.data(), piece.size() - z.avail_out);
    } while (z.avail_out == 0);
  } while (flush != Z_FINISH);
  deflateEnd(&z);
  return out;
}

}  // namespace sfrdem::io
