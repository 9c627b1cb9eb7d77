// thermo.csv's file grows with its table (io/growing_csv.hpp): each row is on disk once added, and
// opening again from a table restored to fewer rows (a run resumed from its last checkpoint) drops
// the rows appended after it; a disk that fills up in the middle of a row leaves the file at its
// last whole row.
#include "io/growing_csv.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <csignal>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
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

TEST(GrowingCsv, ADiskThatFillsUpInARowLeavesTheFileAtItsLastWholeRow) {
  const std::string path = fresh_path();
  const std::string header = "time,energy\n", row = "1,0.10000000000000001\n";
  // A child process whose files may not grow beyond the header, two rows and half of a third (a write
  // beyond RLIMIT_FSIZE fails with EFBIG as one beyond a full disk fails with ENOSPC, and needs no
  // privileges); it adds rows until one fails, and says by its exit status whether the failure
  // named the file.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlim_t limit = header.size() + 2 * row.size() + row.size() / 2;
    const rlimit bytes{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &bytes);
    ::signal(SIGXFSZ, SIG_IGN);  // a failed write, not a killed process
    GrowingCsv csv({"time", "energy"});
    csv.open(path);
    try {
      for (int i = 0; i < 10; ++i) csv.add_row({1.0, 0.1});
    } catch (const std::runtime_error& e) {
      csv.add_row({1.0, 0.1});  // once failed, rows go to the table only
      ::_exit(std::string(e.what()).find(path) != std::string::npos && csv.table().rows() == 4 ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no row failed; 2: the error did not name the file, or the table lost a row";
  EXPECT_EQ(testing::read_text(path), header + row + row) << "the half row is cut off";
  EXPECT_EQ(CsvTable::read(path).rows(), 2u);
}

}  // namespace
}  // namespace sfrdem::io
