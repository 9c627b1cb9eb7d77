// Checkpoints that lie: a real run's checkpoint, damaged, cut short, from another scene, or resumed
// with other inputs, is refused by `sfrdem run --resume` with exit 2 and a message naming the file (or
// the keys that differ), and the folder is left as it was: the manifest is not rewritten.
#include "program_support.hpp"

#include "io/framed_file.hpp"
#include "measure/profile_serialization.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sfrdem::testing {
namespace {

namespace fs = std::filesystem;

// A run stopped early with a checkpoint: the folder, and the scene file it ran.
struct StoppedRun {
  std::string dir, scene;
};

StoppedRun stopped_run(const std::string& root, const std::string& name, const nlohmann::json& scene) {
  StoppedRun run{root + "/" + name, write_json_file(root, name + ".json", scene)};
  const auto r = run_sfrdem({"run", run.scene, "--out", run.dir, "--stop-at", "0.2"});
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_TRUE(fs::exists(run.dir + "/checkpoint.bin")) << r.output;
  return run;
}

void put(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// Rewrites a checkpoint as an older build would have written it: its recorded inputs (a u64 length,
// then the JSON text, before the state) without output.compress, framed and checksummed again.
void drop_compress_from_checkpoint(const std::string& path) {
  const io::FrameKind checkpoint{"SFRDEMCK", 1, "checkpoint"};
  const std::string payload = io::read_framed(path, checkpoint);
  std::istringstream in(payload);
  const std::uint64_t length = binary::Reader(in, path).u64();
  nlohmann::json inputs = nlohmann::json::parse(payload.substr(8, length));
  ASSERT_TRUE(inputs["output"].contains("compress"));
  inputs["output"].erase("compress");
  std::ostringstream out;
  const std::string text = inputs.dump();
  binary::put_u64(out, text.size());
  out << text << payload.substr(8 + length);
  io::write_framed(path, checkpoint, out.str());
}

// Resumes with `checkpoint` in place of the run's own; expects exit 2 saying `reason`, the manifest untouched.
void expect_refused(const StoppedRun& run, const std::string& checkpoint, const std::string& reason,
                    const std::string& scene_file = "") {
  const std::string own = read_text(run.dir + "/checkpoint.bin"), manifest = read_text(run.dir + "/manifest.json");
  put(run.dir + "/checkpoint.bin", checkpoint);
  const auto r = run_sfrdem({"run", scene_file.empty() ? run.scene : scene_file, "--resume", run.dir});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
  EXPECT_EQ(read_text(run.dir + "/manifest.json"), manifest) << "the refused resume rewrote the manifest";
  put(run.dir + "/checkpoint.bin", own);
}

TEST(CheckpointFile, DamagedShortForeignAndMismatchedCheckpointsAreRefused) {
  const std::string root = fresh_folder("checkpoint-file");
  const StoppedRun silo = stopped_run(root, "silo", quick_silo());
  auto other = quick_silo();
  other["particles"]["count"] = 120;
  other["geometry"]["half_width"] = 4;
  const StoppedRun smaller = stopped_run(root, "smaller", other);
  const std::string good = read_text(silo.dir + "/checkpoint.bin");
  const std::string file = silo.dir + "/checkpoint.bin";

  std::string flipped = good;
  for (int k = 0; k < 20; ++k) flipped[100 + 37 * k] = static_cast<char>(flipped[100 + 37 * k] ^ 0x5a);
  expect_refused(silo, flipped, file + ": is corrupt (checksum mismatch)");
  expect_refused(silo, good.substr(0, good.size() / 2), file + ": is truncated");
  expect_refused(silo, "not a checkpoint at all", file + ": is not an sfrdem checkpoint");
  // A whole checkpoint of another silo (fewer particles, other walls): it carries its inputs.
  expect_refused(silo, read_text(smaller.dir + "/checkpoint.bin"),
                 file + ": was written for other inputs (they differ at geometry.half_width, particles.count)");

  // Other inputs: the keys that differ are named.
  auto changed = quick_silo();
  changed["drain"]["friction"] = 0.4;
  changed["time"]["dt"] = 1e-4;
  const std::string changed_file = write_json_file(root, "changed.json", changed);
  expect_refused(silo, good, "(at drain.friction, time.dt)", changed_file);

  // The good checkpoint still resumes to the end.
  const auto r = run_sfrdem({"run", silo.scene, "--resume", silo.dir});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// A run begun by an older build recorded no value for the keys added since: it resumes if the scene
// leaves them at their defaults (what the older build did), and not if it sets one otherwise.
TEST(CheckpointFile, ARunRecordedWithoutKeysAddedSinceResumesWhereTheyKeepTheirDefaults) {
  const std::string root = fresh_folder("checkpoint-older-build");
  auto older = [&](const std::string& name) {
    const StoppedRun run = stopped_run(root, name, quick_silo());
    nlohmann::json manifest = read_json(run.dir + "/manifest.json");
    EXPECT_EQ(manifest["inputs"]["output"]["compress"], false);
    manifest["inputs"]["output"].erase("compress");
    put(run.dir + "/manifest.json", manifest.dump(2));
    drop_compress_from_checkpoint(run.dir + "/checkpoint.bin");
    return run;
  };
  const StoppedRun same = older("same");
  const auto resumed = run_sfrdem({"run", same.scene, "--resume", same.dir});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;

  const StoppedRun other = older("other");
  auto compressed = quick_silo();
  compressed["output"]["compress"] = true;
  const auto refused = run_sfrdem({"run", write_json_file(root, "compressed.json", compressed), "--resume", other.dir});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("(at output.compress)"), std::string::npos) << refused.output;

  // A key this build no longer knows cannot be read as it was meant: refused, named.
  nlohmann::json manifest = read_json(other.dir + "/manifest.json");
  manifest["inputs"]["output"]["compress"] = false;
  manifest["inputs"]["output"]["retired_option"] = 3;
  put(other.dir + "/manifest.json", manifest.dump(2));
  const auto unknown = run_sfrdem({"run", other.scene, "--resume", other.dir});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("(at output.retired_option)"), std::string::npos) << unknown.output;
}

TEST(CheckpointFile, ASecondRunOnALiveFolderIsRefused) {
  const std::string root = fresh_folder("checkpoint-lock");
  auto scene = quick_silo();
  scene["drain"]["duration"] = 200;  // long enough to be caught running
  scene["measure"]["window_end"] = 200;
  const std::string file = write_json_file(root, "long.json", scene);
  const std::string dir = root + "/long";
  const pid_t first = start_sfrdem({"run", file, "--out", dir}, root + "/first.log");
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir + "/checkpoint.bin"); }, 120)) << read_text(root + "/first.log");
  const auto forced = run_sfrdem({"run", file, "--out", dir, "--force"});
  EXPECT_EQ(forced.exit_code, 2) << forced.output;
  EXPECT_NE(forced.output.find("is in use by another sfrdem run"), std::string::npos) << forced.output;
  const auto resumed = run_sfrdem({"run", file, "--resume", dir});
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  ::kill(first, SIGTERM);
  EXPECT_EQ(wait_for_exit(first), 130);
  EXPECT_TRUE(fs::exists(dir + "/checkpoint.bin"));  // --force cleared nothing
}

}  // namespace
}  // namespace sfrdem::testing
