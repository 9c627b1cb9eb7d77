// Snapshot files: an exact round trip, the frame of a live simulation, and a clear error naming the
// file for every way a file can be wrong.
#include "io/checksum.hpp"
#include "io/config_error.hpp"
#include "io/snapshot_file.hpp"

#include "../engine/test_support.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace sfrdem::io {
namespace {

namespace fs = std::filesystem;

struct TempFolder {
  fs::path path;
  TempFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() / (std::string("sfrdem-") + test->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

SnapshotFrame sample_frame(bool with_velocities) {
  SnapshotFrame f;
  f.positions.step = 123456789012ull;
  f.positions.time = 1.0 / 3.0;
  f.positions.images.periodic = {false, true, true};
  f.positions.images.lo = Vec3(-75.0, 0.0, -1e-300);
  f.positions.images.hi = Vec3(75.0, 8.0, 1e300);
  f.positions.images.wedge_angle = std::numbers::pi / 6.0;
  f.positions.images.wedge_centre = Vec3(0.1, -0.2, 0.0);
  f.with_velocities = with_velocities;
  // Values whose bits a text format or a careless cast would change: -0, a subnormal, extremes.
  const double awkward[] = {-0.0, std::numeric_limits<double>::denorm_min(), 1.0 / 7.0, -1e308, 0.1};
  for (int k = 0; k < 5; ++k) {
    f.positions.id.push_back((std::uint64_t{1} << 63) + k);
    f.positions.x.push_back(Vec3(awkward[k], awkward[(k + 1) % 5], awkward[(k + 2) % 5]));
    if (with_velocities) f.velocities.push_back(Vec3(awkward[(k + 3) % 5], -awkward[k], k));
    f.radius.push_back(0.5 + awkward[(k + 4) % 5] * 1e-3);
    f.group.push_back(static_cast<Group>(k % 3));
  }
  return f;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  return true;
}

void expect_identical(const SnapshotFrame& a, const SnapshotFrame& b) {
  EXPECT_EQ(a.positions.step, b.positions.step);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.positions.time), std::bit_cast<std::uint64_t>(b.positions.time));
  EXPECT_TRUE(a.positions.images == b.positions.images);
  EXPECT_TRUE(same_bits(a.positions.images.lo, b.positions.images.lo));
  EXPECT_EQ(a.with_velocities, b.with_velocities);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.velocities.size(), b.velocities.size());
  EXPECT_EQ(a.positions.id, b.positions.id);
  EXPECT_EQ(a.group, b.group);
  ASSERT_EQ(a.radius.size(), b.radius.size());
  for (std::size_t k = 0; k < a.positions.size(); ++k) {
    EXPECT_TRUE(same_bits(a.positions.x[k], b.positions.x[k])) << k;
    if (!a.radius.empty()) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.radius[k]), std::bit_cast<std::uint64_t>(b.radius[k])) << k;
    }
    if (a.with_velocities) {
      EXPECT_TRUE(same_bits(a.velocities[k], b.velocities[k])) << k;
    }
  }
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The reader must refuse the file as bad input (io::ConfigError: exit status 2) with a message that
// names the file and says `reason`.
void expect_read_error(const std::string& path, const std::string& reason) {
  try {
    read_snapshot(path);
    ADD_FAILURE() << path << " was read without error; expected: " << reason;
  } catch (const io::ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
  }
}

TEST(SnapshotFile, RoundTripIsBitExactWithAndWithoutVelocities) {
  TempFolder folder;
  for (bool with_velocities : {false, true}) {
    const SnapshotFrame frame = sample_frame(with_velocities);
    const std::string path = folder.file(with_velocities ? "v.snap" : "x.snap");
    write_snapshot(path, frame);
    expect_identical(frame, read_snapshot(path));
    // Size is the documented layout: 124-byte header, 41 or 65 bytes per particle, 4-byte checksum.
    EXPECT_EQ(fs::file_size(path), 124u + 5u * (with_velocities ? 65u : 41u) + 4u);
  }
  // No temporary file is left beside the target.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.path), fs::directory_iterator()), 2);
}

TEST(SnapshotFile, FrameOfALiveSimulation) {
  Simulation s(testing::hooke_settings());
  s.boundaries().set_periodic_box(Vec3::Zero(), Vec3(10.0, 8.0, 10.0), {true, true, false});
  s.particles().add(testing::sphere(5, Vec3(1.0, 1.0, 1.0), Vec3(0.5, 0.0, 0.0)));
  s.particles().add(testing::sphere(9, Vec3(3.0, 1.0, 1.0), Vec3(-0.5, 0.0, 0.0)));
  s.set_group(1, Group::frozen);
  s.initialise();
  s.run(10);
  const SnapshotFrame f = snapshot_of(s, true);
  EXPECT_EQ(f.positions.step, 10u);
  EXPECT_EQ(f.positions.time, s.time());
  EXPECT_TRUE(f.positions.images == PeriodicImages::of(s.boundaries()));
  EXPECT_TRUE(f.positions.images.periodic[1]);
  EXPECT_EQ(f.positions.id, s.particles().id);
  EXPECT_EQ(f.positions.x, s.particles().x);
  EXPECT_EQ(f.velocities, s.particles().v);
  EXPECT_EQ(f.group, s.particles().group);
  EXPECT_EQ(f.radius, s.particles().radius);
  EXPECT_TRUE(snapshot_of(s, false).velocities.empty());
}

TEST(SnapshotFile, WrongMagicVersionTruncationTrailingBytesAndCorruptionAreReported) {
  TempFolder folder;
  const std::string good = folder.file("good.snap");
  write_snapshot(good, sample_frame(true));
  const std::string bytes = read_bytes(good);

  expect_read_error(folder.file("missing.snap"), "cannot open");

  const std::string bad = folder.file("bad.snap");
  std::string wrong_magic = bytes;
  wrong_magic[3] = 'X';
  write_bytes(bad, wrong_magic);
  expect_read_error(bad, "wrong magic");

  std::string future = bytes;
  future[8] = 3;  // the version field follows the 8-byte magic
  write_bytes(bad, future);
  expect_read_error(bad, "format version 3");

  // Every cut is reported as truncated: each length through the header and the first particle,
  // then a spread of lengths to one byte short.
  std::vector<std::size_t> cuts;
  for (std::size_t length = 0; length < 200; ++length) cuts.push_back(length);
  for (std::size_t length = 200; length < bytes.size(); length += 13) cuts.push_back(length);
  cuts.push_back(bytes.size() - 1);
  for (std::size_t length : cuts) {
    write_bytes(bad, bytes.substr(0, length));
    expect_read_error(bad, "truncated");
  }

  write_bytes(bad, bytes + std::string(3, '\0'));
  expect_read_error(bad, "unexpected bytes");

  std::string flipped = bytes;
  flipped[200] ^= 0x10;  // inside the particle records
  write_bytes(bad, flipped);
  expect_read_error(bad, "checksum");

  SnapshotFrame bad_group = sample_frame(false);
  bad_group.group[2] = static_cast<Group>(7);
  write_snapshot(bad, bad_group);  // a valid checksum over an invalid group code
  expect_read_error(bad, "group code 7");
}

TEST(SnapshotFile, InconsistentFrameIsNotWritten) {
  TempFolder folder;
  SnapshotFrame f = sample_frame(true);
  f.velocities.pop_back();
  EXPECT_THROW(write_snapshot(folder.file("f.snap"), f), std::invalid_argument);
  SnapshotFrame g = sample_frame(false);
  g.radius.pop_back();
  EXPECT_THROW(write_snapshot(folder.file("f.snap"), g), std::invalid_argument);
  EXPECT_FALSE(fs::exists(folder.file("f.snap")));
}

// The bytes an earlier build wrote for `frame`: format version 1, the same records without radii.
std::string version_1_bytes(const SnapshotFrame& frame, const std::string& version_2) {
  const std::size_t record = frame.with_velocities ? 65 : 41, n = frame.positions.size();
  std::string out = version_2.substr(0, 124);
  out[8] = 1;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string r = version_2.substr(124 + k * record, record);
    out += r.substr(0, 32) + r.substr(40);  // id and position, then what follows the radius
  }
  const std::uint32_t crc = crc32_of(out.data(), out.size());
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((crc >> (8 * k)) & 0xffu));
  return out;
}

TEST(SnapshotFile, AVersionOneFileIsReadWithoutRadii) {
  TempFolder folder;
  for (bool with_velocities : {false, true}) {
    const SnapshotFrame frame = sample_frame(with_velocities);
    const std::string path = folder.file("v2.snap"), old = folder.file("v1.snap");
    write_snapshot(path, frame);
    write_bytes(old, version_1_bytes(frame, read_bytes(path)));
    EXPECT_EQ(fs::file_size(old), 124u + 5u * (with_velocities ? 57u : 33u) + 4u);
    SnapshotFrame expected = frame;
    expected.radius.clear();
    expect_identical(expected, read_snapshot(old));
  }
}

}  // namespace
}  // namespace sfrdem::io
