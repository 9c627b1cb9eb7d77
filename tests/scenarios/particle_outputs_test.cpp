// output.compress: the same run writes gzipped LAMMPS dumps that read back to the very rows of the
// plain ones, and VTK frames whose arrays are zlib-compressed (their numbers are checked against
// the text form in tests/io/vtk_file_test.cpp).
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "io/lammps_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

TEST(ParticleOutputs, CompressedDumpsAndVtkHoldWhatThePlainOnesDo) {
  auto scene = tiny_silo();
  scene["drain"]["duration"] = 2;
  scene["measure"]["window_start"] = 1;
  scene["measure"]["window_end"] = 2;
  scene["output"]["dump_every"] = 1;
  scene["output"]["vtk_every"] = 1;
  const auto plain = run_scene(scene, fresh_folder("outputs-plain"));
  scene["output"]["compress"] = true;
  const auto packed = run_scene(scene, fresh_folder("outputs-compressed"));

  std::size_t dumps = 0;
  for (const auto& e : fs::directory_iterator(plain.dir + "/dump")) {
    const std::string name = e.path().filename().string();
    const std::string gz = packed.dir + "/dump/" + name + ".gz";
    ASSERT_TRUE(fs::exists(gz)) << gz;
    EXPECT_LT(fs::file_size(gz), 0.75 * fs::file_size(e.path())) << gz;  // about half: doubles in text
    const auto a = io::read_lammps_dump_tables(e.path().string()), b = io::read_lammps_dump_tables(gz);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0].timestep, b[0].timestep);
    EXPECT_EQ(a[0].columns, b[0].columns);
    EXPECT_TRUE(a[0].rows == b[0].rows) << name;
    ++dumps;
  }
  EXPECT_GE(dumps, 5u);
  for (const auto& e : fs::directory_iterator(packed.dir + "/dump"))
    EXPECT_EQ(e.path().extension(), ".gz") << "a compressed run writes only gzipped dumps";

  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(packed.dir + "/vtk")) {
    if (e.path().extension() != ".vtp") continue;
    const std::string xml = read_text(e.path().string());
    EXPECT_NE(xml.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos) << e.path();
    EXPECT_EQ(xml.find("format=\"ascii\">\n"), std::string::npos) << "every particle array is compressed";
    ++frames;
  }
  EXPECT_EQ(frames, dumps);
}

}  // namespace
}  // namespace sfrdem::testing
