// thermo.csv's file grows with its table (io/growing_csv.hpp): each row is on disk once added, and
// opening again from a table restored to fewer rows (a run resumed from its last checkpoint) drops
// the rows appended after it.
#include "io/growing_csv.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sfrdem::io {
namespace {

std::string fresh_path() {
  const auto dir = std::filesystem::temp_directory_path() / ("sfrdem-growing-csv-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return (dir / "thermo.csv").string();
}

TEST(GrowingCsv, EveryRowIsOnDiskOnceAddedAndTheFileEndsAsTheTableWritesIt) {
  const std::string path = fresh_path();
  GrowingCsv csv({"time", "energy"});
  csv.add_row({0.0, 1.5});  // before open(): in the table only
  csv.open(path);
  EXPECT_EQ(testing::read_text(path), "time,energy\n0,1.5\n");
  csv.add_row({1.0, 0.1});
  EXPECT_EQ(testing::read_text(path), "time,energy\n0,1.5\n1,0.10000000000000001\n");
  csv.add_row({2.0, std::nan("")});
  EXPECT_EQ(testing::read_text(path), csv.table().text());
  EXPECT_EQ(CsvTable::read(path).column("energy")[1], 0.1) << "full precision";
}

TEST(GrowingCsv, OpeningFromARestoredTableDropsTheRowsAppendedAfterIt) {
  const std::string path = fresh_path();
  std::stringstream checkpoint;
  {
    GrowingCsv run({"time"});
    run.open(path);
    run.add_row({0.0});
    run.table().save(checkpoint);  // the last checkpoint
    run.add_row({1.0});
    run.add_row({2.0});
  }  // killed here: the file has rows the checkpoint does not
  EXPECT_EQ(testing::read_text(path), "time\n0\n1\n2\n");
  GrowingCsv resumed({"time"});
  resumed.table().load(checkpoint);
  resumed.open(path);
  EXPECT_EQ(testing::read_text(path), "time\n0\n");
  resumed.add_row({1.0});
  EXPECT_EQ(testing::read_text(path), "time\n0\n1\n");
}

}  // namespace
}  // namespace sfrdem::io
