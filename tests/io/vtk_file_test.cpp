// VTK output for ParaView: the .vtp structure read back by a minimal XML scan, and the .pvd
// collection kept in step with the frames, across a resumed run.
#include "io/vtk_file.hpp"

#include "../engine/test_support.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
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
  }
  ~TempFolder() { fs::remove_all(path); }
};

using sfrdem::testing::read_text;

std::string attribute(const std::string& tag, const std::string& name) {
  const auto a = tag.find(" " + name + "=\"");
  if (a == std::string::npos) return "";
  const auto begin = a + name.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

struct Array {
  std::string type;
  int components = 1;
  std::vector<double> values;
};

// Every DataArray by name: its type, components and numbers (parsed back with from_chars, exact).
std::map<std::string, Array> data_arrays(const std::string& xml) {
  std::map<std::string, Array> arrays;
  for (auto at = xml.find("<DataArray"); at != std::string::npos; at = xml.find("<DataArray", at + 1)) {
    const auto tag_end = xml.find('>', at);
    const auto close = xml.find("</DataArray>", tag_end);
    const std::string tag = xml.substr(at, tag_end - at);
    Array a;
    a.type = attribute(tag, "type");
    const std::string components = attribute(tag, "NumberOfComponents");
    if (!components.empty()) a.components = std::stoi(components);
    std::istringstream body(xml.substr(tag_end + 1, close - tag_end - 1));
    for (std::string word; body >> word;) {
      double v;
      const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
      EXPECT_EQ(r.ptr, word.data() + word.size()) << word;
      a.values.push_back(v);
    }
    arrays[attribute(tag, "Name")] = a;
  }
  return arrays;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

ParticleStore three_particles() {
  ParticleStore p;
  p.add(testing::sphere(11, Vec3(0.1, -0.2, 1.0 / 3.0), Vec3(1.0, 2.0, 3.0)));
  p.add(testing::sphere(12, Vec3(1e-17, 5.0, 7.25), Vec3(-1.0, 0.0, 1e-300), 1.2));
  p.add(testing::sphere(13, Vec3(-3.0, 2.0, 1.0)));
  p.group[1] = Group::frozen;
  p.group[2] = Group::driven;
  p.omega[0] = Vec3(0.0, 0.0, 0.01);
  p.f[2] = Vec3(4.0, -5.0, 6.5);
  return p;
}

TEST(VtkFile, PolyDataHoldsPointsVertsAndEveryPointArray) {
  TempFolder folder;
  fs::create_directories(folder.path);
  const std::string path = (folder.path / "frame.vtp").string();
  const ParticleStore p = three_particles();
  write_vtk_particles(path, p, 12.5, 125000);
  const std::string xml = read_text(path);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfVerts=\"3\""), std::string::npos);
  // Balanced elements: each opened once and closed once.
  for (const char* element : {"VTKFile", "PolyData", "Piece", "PointData", "Points", "Verts", "FieldData"}) {
    EXPECT_EQ(count(xml, std::string("<") + element + ">") + count(xml, std::string("<") + element + " "), 1u) << element;
    EXPECT_EQ(count(xml, std::string("</") + element + ">"), 1u) << element;
  }
  EXPECT_EQ(count(xml, "<DataArray"), count(xml, "</DataArray>"));

  const auto arrays = data_arrays(xml);
  const auto expect_vectors = [&](const std::string& name, const std::vector<Vec3>& truth) {
    ASSERT_TRUE(arrays.count(name)) << name;
    const Array& a = arrays.at(name);
    EXPECT_EQ(a.type, "Float64");
    EXPECT_EQ(a.components, 3);
    ASSERT_EQ(a.values.size(), 9u) << name;
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(a.values[3 * k + c], truth[k][c]) << name << " " << k;
  };
  expect_vectors("position", p.x);
  expect_vectors("velocity", p.v);
  expect_vectors("angular_velocity", p.omega);
  expect_vectors("force", p.f);
  EXPECT_EQ(arrays.at("id").type, "UInt64");
  EXPECT_EQ(arrays.at("id").values, (std::vector<double>{11, 12, 13}));
  EXPECT_EQ(arrays.at("radius").values, (std::vector<double>{0.5, 0.6, 0.5}));
  EXPECT_EQ(arrays.at("group").type, "UInt8");
  EXPECT_EQ(arrays.at("group").values, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(arrays.at("connectivity").values, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(arrays.at("offsets").values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(arrays.at("TimeValue").values, (std::vector<double>{12.5}));
  EXPECT_EQ(arrays.at("step").values, (std::vector<double>{125000}));
}

// The appended, zlib-compressed arrays of a .vtp decoded as VTK's reader does (header of UInt64s:
// blocks, block size, partial last block, compressed sizes; then the blocks), into numbers.
std::map<std::string, Array> compressed_arrays(const std::string& xml) {
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const auto data_at = xml.find('_', xml.find(marker)) + 1;
  std::map<std::string, Array> arrays;
  for (auto at = xml.find("<DataArray"); at != std::string::npos; at = xml.find("<DataArray", at + 1)) {
    const std::string tag = xml.substr(at, xml.find('>', at) - at);
    if (attribute(tag, "format") != "appended") continue;
    const char* head = xml.data() + data_at + std::stoull(attribute(tag, "offset"));
    std::uint64_t blocks, block_size, last;
    std::memcpy(&blocks, head, 8);
    std::memcpy(&block_size, head + 8, 8);
    std::memcpy(&last, head + 16, 8);
    std::string raw;
    const char* packed = head + 24 + 8 * blocks;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      std::uint64_t packed_size;
      std::memcpy(&packed_size, head + 24 + 8 * b, 8);
      uLongf size = (b + 1 == blocks && last != 0) ? last : block_size;
      std::string block(size, '\0');
      EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &size, reinterpret_cast<const Bytef*>(packed),
                           packed_size), Z_OK);
      raw.append(block.data(), size);
      packed += packed_size;
    }
    Array a;
    a.type = attribute(tag, "type");
    a.components = std::stoi(attribute(tag, "NumberOfComponents"));
    const auto read_all = [&](auto zero) {
      using T = decltype(zero);
      EXPECT_EQ(raw.size() % sizeof(T), 0u);
      for (std::size_t k = 0; k < raw.size() / sizeof(T); ++k) {
        T v;
        std::memcpy(&v, raw.data() + k * sizeof(T), sizeof(T));
        a.values.push_back(static_cast<double>(v));
      }
    };
    if (a.type == "Float64") read_all(double{});
    else if (a.type == "UInt64") read_all(std::uint64_t{});
    else if (a.type == "Int64") read_all(std::int64_t{});
    else if (a.type == "UInt8") read_all(std::uint8_t{});
    else ADD_FAILURE() << "unexpected type " << a.type;
    arrays[attribute(tag, "Name")] = a;
  }
  return arrays;
}

TEST(VtkFile, CompressedFramesHoldTheSameNumbersAsTextOnes) {
  TempFolder folder;
  fs::create_directories(folder.path);
  ParticleStore p = three_particles();
  // Enough particles for several zlib blocks of 1 MiB in the 3-vectors (24 bytes per particle).
  for (int k = 0; k < 100000; ++k)
    p.add(testing::sphere(100 + k, Vec3(0.001 * k, std::sin(k), 1.0 / (k + 1)), Vec3(k % 7, -0.5, 1e-3 * k)));
  const std::string text = (folder.path / "text.vtp").string(), packed = (folder.path / "packed.vtp").string();
  write_vtk_particles(text, p, 12.5, 125000, VtkEncoding::ascii);
  write_vtk_particles(packed, p, 12.5, 125000, VtkEncoding::zlib);
  const std::string xml = read_text(packed);
  EXPECT_NE(xml.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_LT(fs::file_size(packed), fs::file_size(text) / 2);
  const auto expected = data_arrays(read_text(text));
  const auto decoded = compressed_arrays(xml);
  for (const char* name : {"id", "radius", "group", "velocity", "angular_velocity", "force", "position", "connectivity",
                           "offsets"}) {
    ASSERT_TRUE(decoded.count(name)) << name;
    EXPECT_EQ(decoded.at(name).type, expected.at(name).type) << name;
    EXPECT_EQ(decoded.at(name).components, expected.at(name).components) << name;
    EXPECT_TRUE(decoded.at(name).values == expected.at(name).values) << name << ": not the same numbers, bit for bit";
  }
  EXPECT_EQ(decoded.at("position").values.size(), 3 * p.size());
}

std::vector<std::pair<double, std::string>> collection(const std::string& path) {
  const std::string xml = read_text(path);
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\""), std::string::npos);
  std::vector<std::pair<double, std::string>> out;
  for (auto at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1)) {
    const std::string tag = xml.substr(at, xml.find("/>", at) - at);
    out.emplace_back(std::stod(attribute(tag, "timestep")), attribute(tag, "file"));
  }
  return out;
}

TEST(VtkFile, SeriesListsItsFramesAndAResumedRunReplacesTheRedoneOnes) {
  TempFolder folder;
  const ParticleStore p = three_particles();
  {
    VtkSeries series(folder.path.string());
    for (int k = 0; k < 3; ++k) series.add(p, 0.5 * k, 5000u * k);
    const auto listed = collection(series.collection_path());
    ASSERT_EQ(listed.size(), 3u);
    EXPECT_EQ(listed[2].first, 1.0);
    EXPECT_EQ(listed[2].second, "particles_000010000.vtp");
    for (const auto& [time, file] : listed) EXPECT_TRUE(fs::exists(folder.path / file)) << file;
  }
  // A run resumed from a checkpoint at t = 0.5 redoes that frame: the list continues from there.
  VtkSeries resumed(folder.path.string());
  ASSERT_EQ(resumed.entries().size(), 3u);
  resumed.add(p, 0.5, 5000);
  const auto listed = collection(resumed.collection_path());
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].second, "particles_000000000.vtp");
  EXPECT_EQ(listed[1].first, 0.5);
  EXPECT_EQ(listed[1].second, "particles_000005000.vtp");
}

TEST(VtkFile, ForeignCollectionIsRejected) {
  TempFolder folder;
  fs::create_directories(folder.path);
  std::ofstream((folder.path / "particles.pvd").string()) << "not xml";
  EXPECT_THROW(VtkSeries(folder.path.string()), std::runtime_error);
}

}  // namespace
}  // namespace sfrdem::io
