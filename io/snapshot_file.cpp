#include "io/snapshot_file.hpp"

#include "measure/profile_serialization.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checksum.hpp"
#include "io/config_error.hpp"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace sfrdem::io {

namespace {

constexpr char kMagic[9] = "SFRDEMSN";
constexpr std::uint32_t kVelocitiesFlag = 1u;
// magic, version, flags, step, time, periodic mask, lo, hi, wedge angle, wedge centre, count
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 4 + 24 + 24 + 8 + 24 + 8;
constexpr std::size_t kChecksumBytes = 4;

std::size_t record_bytes(std::uint32_t version, bool with_velocities) {
  return 8 + 24 + (version >= 2 ? 8 : 0) + (with_velocities ? 24 : 0) + 1;
}

void check_consistent(const SnapshotFrame& f) {
  const std::size_t n = f.positions.id.size();
  if (f.positions.x.size() != n || f.group.size() != n || f.radius.size() != n ||
      (f.with_velocities && f.velocities.size() != n) ||
      (!f.with_velocities && !f.velocities.empty()))
    throw std::invalid_argument("snapshot frame: ids, positions, radii, velocities and groups differ in number");
}

}  // namespace

SnapshotFrame snapshot_of(const Simulation& simulation, bool with_velocities) {
  SnapshotFrame frame;
  frame.positions = capture_positions(simulation);
  frame.with_velocities = with_velocities;
  if (with_velocities) frame.velocities = simulation.particles().v;
  frame.group = simulation.particles().group;
  frame.radius = simulation.particles().radius;
  return frame;
}

void write_snapshot(const std::string& path, const SnapshotFrame& frame) {
  check_consistent(frame);
  using namespace binary;
  std::ostringstream buffer;
  const PositionFrame& p = frame.positions;
  put_tag(buffer, kMagic);
  put_u32(buffer, kSnapshotFormatVersion);
  put_u32(buffer, frame.with_velocities ? kVelocitiesFlag : 0u);
  put_u64(buffer, p.step);
  put_f64(buffer, p.time);
  const auto& im = p.images;
  put_u32(buffer, (im.periodic[0] ? 1u : 0u) | (im.periodic[1] ? 2u : 0u) | (im.periodic[2] ? 4u : 0u));
  put_vec3(buffer, im.lo);
  put_vec3(buffer, im.hi);
  put_f64(buffer, im.wedge_angle);
  put_vec3(buffer, im.wedge_centre);
  put_u64(buffer, p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    put_u64(buffer, p.id[k]);
    put_vec3(buffer, p.x[k]);
    put_f64(buffer, frame.radius[k]);
    if (frame.with_velocities) put_vec3(buffer, frame.velocities[k]);
    const char g = static_cast<char>(frame.group[k]);
    buffer.write(&g, 1);
  }
  std::string bytes = std::move(buffer).str();
  const std::uint32_t crc = crc32_of(bytes.data(), bytes.size());
  write_atomically(
      path,
      [&](std::ostream& out) {
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        put_u32(out, crc);
      },
      true);
}

SnapshotFrame read_snapshot(const std::string& path) {
  std::string bytes;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw ConfigError(path, "", "cannot open the snapshot file");
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) throw std::runtime_error(path + ": read error");
  }
  // A damaged or foreign file is bad input (exit 2), named with what is wrong with it.
  const auto fail = [&](const std::string& reason) -> void { throw ConfigError(path, "", reason); };
  if (bytes.size() >= 8 && bytes.compare(0, 8, kMagic, 8) != 0)
    fail("is not an sfrdem snapshot (wrong magic)");
  if (bytes.size() < kHeaderBytes)
    fail("is truncated (" + std::to_string(bytes.size()) + " bytes, shorter than the " +
         std::to_string(kHeaderBytes) + "-byte header)");

  std::istringstream stream(bytes);
  binary::Reader in(stream, path);
  in.expect_tag(kMagic);
  const std::uint32_t version = in.u32();
  if (version != kSnapshotFormatVersion && version != 1)
    fail("has snapshot format version " + std::to_string(version) + "; this build reads versions 1 to " +
         std::to_string(kSnapshotFormatVersion));
  const std::uint32_t flags = in.u32();
  if (flags & ~kVelocitiesFlag) fail("is corrupt (unknown flags " + std::to_string(flags) + ")");
  SnapshotFrame frame;
  frame.with_velocities = flags & kVelocitiesFlag;
  PositionFrame& p = frame.positions;
  p.step = in.u64();
  p.time = in.f64();
  const std::uint32_t mask = in.u32();
  if (mask > 7u) fail("is corrupt (periodic-axis mask " + std::to_string(mask) + ")");
  for (int a = 0; a < 3; ++a) p.images.periodic[a] = (mask >> a) & 1u;
  p.images.lo = in.vec3();
  p.images.hi = in.vec3();
  p.images.wedge_angle = in.f64();
  p.images.wedge_centre = in.vec3();
  const std::uint64_t n = in.u64();

  // Check the length before allocating anything for n particles.
  const std::size_t record = record_bytes(version, frame.with_velocities);
  const std::size_t body = bytes.size() - kHeaderBytes;
  if (n > (body / record) || body - n * record < kChecksumBytes)
    fail("is truncated: " + std::to_string(n) + " particles need " +
         std::to_string(kHeaderBytes + n * record + kChecksumBytes) + " bytes, the file has " +
         std::to_string(bytes.size()));
  if (const std::size_t extra = body - n * record - kChecksumBytes; extra != 0)
    fail("has " + std::to_string(extra) + " unexpected bytes after the particles");
  const std::size_t crc_at = bytes.size() - kChecksumBytes;
  std::uint32_t stored = 0;
  for (int k = 0; k < 4; ++k) stored |= std::uint32_t{static_cast<unsigned char>(bytes[crc_at + k])} << (8 * k);
  if (stored != crc32_of(bytes.data(), crc_at)) fail("is corrupt (checksum mismatch)");

  p.id.resize(n);
  p.x.resize(n);
  frame.group.resize(n);
  if (frame.with_velocities) frame.velocities.resize(n);
  if (version >= 2) frame.radius.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.id[k] = in.u64();
    p.x[k] = in.vec3();
    if (version >= 2) frame.radius[k] = in.f64();
    if (frame.with_velocities) frame.velocities[k] = in.vec3();
    char g;
    stream.read(&g, 1);
    const auto code = static_cast<unsigned char>(g);
    if (code > static_cast<unsigned char>(Group::driven))
      fail("is corrupt (particle " + std::to_string(k) + " has group code " + std::to_string(code) + ")");
    frame.group[k] = static_cast<Group>(code);
  }
  return frame;
}

}  // namespace sfrdem::io
