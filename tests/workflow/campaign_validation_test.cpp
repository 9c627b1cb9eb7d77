// Bad campaigns are refused before anything runs: `sfrdem sweep` exits with status 2, names the
// campaign file, the JSON path and the reason (and for a value the scene refuses, the case), and
// writes nothing.
#include "program_support.hpp"
#include "scene_fixtures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sfrdem::testing {
namespace {

using nlohmann::json;

struct Refusal {
  std::string name;
  json campaign;                         // "base" filled in with the quick silo unless given
  std::vector<std::string> in_message;   // each must appear in the error
};

void expect_refused(const Refusal& r) {
  const std::string dir = fresh_folder("campaign-refused-" + r.name);
  json campaign = r.campaign;
  if (!campaign.contains("base")) campaign["base"] = quick_silo();
  const std::string file = write_json_file(dir, r.name + ".json", campaign);
  const std::string out = dir + "/results";
  const auto result = run_sfrdem({"sweep", file, "--out", out, "--throughput", "1e7"});
  EXPECT_EQ(result.exit_code, 2) << r.name << ": " << result.output;
  EXPECT_NE(result.output.find(file), std::string::npos) << r.name << ": the error names the file: " << result.output;
  for (const auto& part : r.in_message)
    EXPECT_NE(result.output.find(part), std::string::npos) << r.name << ": expected '" << part << "' in: " << result.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << r.name << ": something was written";
}

TEST(CampaignValidation, UnknownBaseSceneIsRefused) {
  expect_refused({"unknown-scene", json::parse(R"({"campaign": "t", "base": {"scenario": "hopper"},
                                                  "vary": {"contact.mu": [0.1]}})"),
                  {"base.scenario", "unknown scenario 'hopper'", "couette", "silo"}});
  expect_refused({"missing-base-file", json::parse(R"({"campaign": "t", "base": "no/such/scene.json"})"),
                  {"base", "does not exist"}});
  // Found by the fuzz harness's long mode: an empty name is the campaign's own folder, which was read
  // as JSON and refused under the folder's name, not the campaign's.
  expect_refused({"base-folder", json::parse(R"({"campaign": "t", "base": ""})"), {"base", "is a folder, not a scene file"}});
}

// Found by the fuzz harness's long mode: a number beyond a double's range escaped the JSON reader as
// the parser's own exception. It is a malformed file like any other.
TEST(CampaignValidation, ANumberBeyondADoubleIsMalformedJson) {
  const std::string dir = fresh_folder("campaign-refused-overflow");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/overflow.json";
  std::ofstream(file) << R"({"campaign": "t", "base": {"scenario": "silo", "contact": {"mu": 9.2e41466249630105}}})";
  const auto result = run_sfrdem({"sweep", file, "--out", dir + "/results", "--throughput", "1e7"});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(file + ": malformed JSON: number overflow"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/results"));
}

TEST(CampaignValidation, EmptyListsAreRefused) {
  expect_refused({"empty-values", json::parse(R"({"campaign": "t", "vary": {"contact.mu": []}})"),
                  {"vary[\"contact.mu\"]", "empty list"}});
  expect_refused({"empty-vary", json::parse(R"({"campaign": "t", "vary": {}})"), {"vary", "empty"}});
  expect_refused({"empty-cases", json::parse(R"({"campaign": "t", "cases": []})"), {"cases", "empty list"}});
  expect_refused({"not-a-list", json::parse(R"({"campaign": "t", "vary": {"contact.mu": 0.3}})"),
                  {"vary[\"contact.mu\"]", "must be a list"}});
}

TEST(CampaignValidation, KeysTheSceneDoesNotHaveAreRefused) {
  expect_refused({"unknown-key", json::parse(R"({"campaign": "t", "vary": {"contact.muu": [0.1, 0.3]}})"),
                  {"vary[\"contact.muu\"]", "scene 'silo' has no key 'contact.muu'", "contact.mu"}});
  // The silo has no shear.* (that is the Couette's).
  expect_refused({"other-scenes-key", json::parse(R"({"campaign": "t", "cases": [{"shear.angular_velocity": 0.1}]})"),
                  {"cases[0][\"shear.angular_velocity\"]", "scene 'silo' has no key 'shear.angular_velocity'"}});
  expect_refused({"section", json::parse(R"({"campaign": "t", "vary": {"contact": [0.1]}})"),
                  {"'contact' is a section of scene 'silo'"}});
  expect_refused({"scenario", json::parse(R"({"campaign": "t", "vary": {"scenario": ["couette"]}})"),
                  {"the scenario cannot change per case"}});
  expect_refused({"top-level", json::parse(R"({"campaign": "t", "varry": {"contact.mu": [0.1]}})"),
                  {"varry", "unknown key"}});
}

TEST(CampaignValidation, ValuesTheSceneRefusesNameTheirCase) {
  expect_refused({"out-of-range", json::parse(R"({"campaign": "t", "vary": {"contact.mu": [0.3, -0.5]}})"),
                  {"vary[\"contact.mu\"][1]", "case 'mu--0.5'", "contact.mu", "out of range"}});
  expect_refused({"wrong-type", json::parse(R"({"campaign": "t", "cases": [{"name": "a", "particles.count": "many"}]})"),
                  {"cases[0][\"particles.count\"]", "case 'a'", "must be an integer"}});
  // A check across keys, made by the scene itself: the window must end after it starts.
  expect_refused({"cross-key", json::parse(R"({"campaign": "t", "cases": [{"name": "late", "measure.window_start": 5}]})"),
                  {"case 'late'", "measure.window_end", "must be later than measure.window_start"}});
}

TEST(CampaignValidation, DuplicateIdsAndScenesAreRefused) {
  expect_refused({"duplicate-values", json::parse(R"({"campaign": "t", "vary": {"contact.mu": [0.3, 0.3]}})"),
                  {"vary[\"contact.mu\"][1]", "case id 'mu-0.3' is used twice"}});
  expect_refused({"duplicate-names", json::parse(R"({"campaign": "t", "cases": [{"name": "a", "contact.mu": 0.1},
                                                                                {"name": "a", "contact.mu": 0.2}]})"),
                  {"cases[1]", "case id 'a' is used twice (also by cases[0])"}});
  expect_refused({"same-scene", json::parse(R"({"campaign": "t", "cases": [{"name": "a", "contact.mu": 0.5},
                                                                           {"name": "b"}]})"),
                  {"case 'b' is the same scene as case 'a'"}});
  expect_refused({"set-twice", json::parse(R"({"campaign": "t", "cases": [{"name": "a", "contact.mu": 0.1}],
                                               "vary": {"contact.mu": [0.2]}})"),
                  {"varies contact.mu, which cases[0] already sets"}});
  expect_refused({"bad-name", json::parse(R"({"campaign": "t", "cases": [{"name": "a/b"}]})"),
                  {"cases[0].name", "cannot name a case folder"}});
}

TEST(CampaignValidation, SyntaxErrorsGiveTheLine) {
  const std::string dir = fresh_folder("campaign-refused-syntax");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/broken.json";
  std::ofstream(file) << "{\"campaign\": \"t\",\n \"vary\": {\"contact.mu\": [0.1,]}}\n";
  const auto result = run_sfrdem({"sweep", file, "--out", dir + "/results"});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("line 2"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/results"));
}

TEST(CampaignValidation, AFolderHoldingOtherRunsIsRefused) {
  const std::string dir = fresh_folder("campaign-refused-folder");
  json campaign = json::parse(R"({"campaign": "t", "vary": {"contact.mu": [0.3, 0.5]}})");
  campaign["base"] = quick_silo();
  const std::string file = write_json_file(dir, "t.json", campaign);
  const std::string out = dir + "/results";
  // A case folder run from other inputs (the campaign was edited since): never mixed, never rerun.
  write_json_file(out + "/cases/mu-0.3", "manifest.json", {{"status", "finished"}, {"inputs", quick_silo()}});
  auto result = run_sfrdem({"sweep", file, "--out", out, "--throughput", "1e7"});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("holds a run of case 'mu-0.3' with other inputs"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/scenes"));
  // Another campaign's folder.
  std::filesystem::remove_all(out);
  write_json_file(out, "campaign_manifest.json", {{"campaign", "another"}});
  result = run_sfrdem({"sweep", file, "--out", out, "--throughput", "1e7"});
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("holds campaign 'another', not 't'"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/scenes"));
}

}  // namespace
}  // namespace sfrdem::testing
