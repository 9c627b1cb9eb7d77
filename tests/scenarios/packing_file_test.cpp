// A packing written by one run and read by another (a campaign's shared packing): a damaged one is
// found by the size and CRC-32 its packing.json records, and refused before the reading run writes
// anything; an undamaged one is read.
#include "program_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

TEST(PackingFile, ADamagedPackingIsRefusedByItsRecordedChecksum) {
  const std::string root = fresh_folder("packing-file");
  const auto made = run_sfrdem({"run", write_json_file(root, "maker.json", quick_silo()), "--out", root + "/maker"});
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const std::string dump = root + "/maker/packing.dump";
  ASSERT_TRUE(read_json(root + "/maker/packing.json").contains("dump_crc32"));

  auto reader = quick_silo();
  reader["packing"] = {{"method", "file"}, {"file", "maker/packing.dump"}};
  const std::string scene = write_json_file(root, "reader.json", reader);
  const auto good = run_sfrdem({"run", scene, "--out", root + "/good", "--stop-at", "0.01"});
  EXPECT_EQ(good.exit_code, 130) << good.output;

  // The record named where its dump belongs is refused with the dump's name.
  reader["packing"]["file"] = "maker/packing.json";
  const auto record = run_sfrdem({"run", write_json_file(root, "record.json", reader), "--out", root + "/record"});
  EXPECT_EQ(record.exit_code, 2) << record.output;
  EXPECT_NE(record.output.find("record.json: packing.file: " + root + "/maker/packing.json is a packing's record; name its dump, " + dump),
            std::string::npos) << record.output;
  EXPECT_FALSE(fs::exists(root + "/record"));

  // One digit changed in a position keeps the file a valid LAMMPS dump: only the checksum can tell.
  std::string text = read_text(dump);
  const std::size_t at = text.rfind("ITEM: ATOMS");
  const std::size_t digit = text.find_first_of("123456789", text.find('\n', at) + 1);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  std::ofstream(dump, std::ios::binary) << text;
  const auto bad = run_sfrdem({"run", scene, "--out", root + "/bad"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("reader.json: packing.file: " + dump), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("is damaged"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(root + "/bad"));
}

}  // namespace
}  // namespace sfrdem::testing
