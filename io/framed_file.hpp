#pragma once
// A binary file that says what it is and whether it is whole: an 8-byte tag naming its kind, a
// format version, the payload's length, the payload, and the payload's CRC-32. Checkpoints are kept
// this way, so that a truncated, damaged or foreign file is refused before anything is read from it.
#include <cstdint>
#include <string>

namespace sfrdem::io {

struct FrameKind {
  const char* tag;        // exactly 8 characters
  std::uint32_t version;  // the format version this build writes and reads
  const char* name;       // for messages: "checkpoint"
};

// Writes the frame atomically (io/atomic_file.hpp): a killed run leaves the previous file whole.
void write_framed(const std::string& path, const FrameKind& kind, const std::string& payload);

// The payload of a whole, undamaged file of this kind. Throws io::ConfigError naming the file and
// what is wrong with it: missing, another kind, another format version, truncated, too long, corrupt.
std::string read_framed(const std::string& path, const FrameKind& kind);

}  // namespace sfrdem::io
