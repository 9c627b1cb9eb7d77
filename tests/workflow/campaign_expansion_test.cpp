// Campaign expansion: the vary product and the cases, their ids, fully resolved self-contained scenes,
// seeds from the ids, and the same files from the same campaign.
#include "program_support.hpp"
#include "scene_fixtures.hpp"

#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/campaign_folder.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

using namespace workflow::campaign;
using nlohmann::json;
using nlohmann::ordered_json;

Campaign expand(const ordered_json& campaign, const std::string& file = "/tmp/sfrdem-campaign/test-campaign.json") {
  return expand_campaign(parse_campaign(campaign, file));
}

ordered_json with_base(ordered_json campaign, const json& base) {
  campaign["base"] = ordered_json::parse(base.dump());
  return campaign;
}

std::vector<std::string> ids(const Campaign& c) {
  std::vector<std::string> out;
  for (const auto& k : c.cases) out.push_back(k.id);
  return out;
}

TEST(CampaignExpansion, VaryIsTheCartesianProductWithTheFirstKeySlowest) {
  const auto c = expand(with_base(ordered_json::parse(R"({"campaign": "t",
      "vary": {"contact.mu": [0.1, 0.3], "shear.angular_velocity": [0.05, 0.1, 0.2]}})"),
                                  tiny_couette()));
  EXPECT_EQ(ids(c), (std::vector<std::string>{"mu-0.1_angular_velocity-0.05", "mu-0.1_angular_velocity-0.1",
                                              "mu-0.1_angular_velocity-0.2", "mu-0.3_angular_velocity-0.05",
                                              "mu-0.3_angular_velocity-0.1", "mu-0.3_angular_velocity-0.2"}));
  EXPECT_EQ(c.varied_keys, (std::vector<std::string>{"contact.mu", "shear.angular_velocity"}));
  EXPECT_DOUBLE_EQ(c.cases[4].scene["contact"]["mu"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(c.cases[4].scene["shear"]["angular_velocity"].get<double>(), 0.1);
  // Everything else is the base's.
  EXPECT_DOUBLE_EQ(c.cases[4].scene["geometry"]["wedge_angle"].get<double>(), 60.0);
  for (const auto& k : c.cases) EXPECT_GT(k.particle_steps, 0.0) << k.id;
}

TEST(CampaignExpansion, LinkedKeysGoInOneCaseAndCombineWithVary) {
  const auto base = tiny_couette();
  const auto c = expand(with_base(ordered_json::parse(R"({"campaign": "t",
      "cases": [{"name": "narrow", "geometry.inner_radius": 9, "geometry.outer_radius": 14.5},
                {"geometry": {"inner_radius": 10, "outer_radius": 15}}],
      "vary": {"contact.mu": [0.1, 0.5]}})"),
                                  base));
  EXPECT_EQ(ids(c), (std::vector<std::string>{"narrow_mu-0.1", "narrow_mu-0.5", "inner_radius-10_outer_radius-15_mu-0.1",
                                              "inner_radius-10_outer_radius-15_mu-0.5"}));
  EXPECT_DOUBLE_EQ(c.cases[1].scene["geometry"]["inner_radius"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(c.cases[1].scene["geometry"]["outer_radius"].get<double>(), 14.5);
  EXPECT_DOUBLE_EQ(c.cases[1].scene["contact"]["mu"].get<double>(), 0.5);
  EXPECT_EQ(c.cases[2].where, "cases[1]");
  ASSERT_EQ(c.cases[2].settings.size(), 3u);  // a section object stands for the keys in it
  EXPECT_EQ(c.cases[2].settings[0].key, "geometry.inner_radius");
}

TEST(CampaignExpansion, KeysSharingTheirLastPartAreNamedInFull) {
  const auto c = expand(with_base(ordered_json::parse(R"({"campaign": "t",
      "vary": {"contact.mu": [0.2], "geometry.wall_friction": [0.4], "measure.bin_width": [0.5]}})"),
                                  tiny_couette()));
  EXPECT_EQ(ids(c), (std::vector<std::string>{"mu-0.2_wall_friction-0.4_bin_width-0.5"}));
  // The box has box.hi and particles.lattice.hi; list values join with '-'.
  const auto d = expand(with_base(ordered_json::parse(R"({"campaign": "t",
      "vary": {"box.hi": [[12, 12, 12]], "particles.lattice.hi": [[6, 6, 6]], "time.dt": [2e-4]}})"),
                                  json::parse(R"({"scenario": "box"})")));
  EXPECT_EQ(ids(d), (std::vector<std::string>{"box.hi-12-12-12_particles.lattice.hi-6-6-6_dt-0.0002"}));
}

TEST(CampaignExpansion, ScenesAreFullyResolvedWithAbsolutePathsAndSeedsFromTheIds) {
  auto base = quick_silo();
  base["packing"] = {{"method", "file"}, {"file", "packings/settled.dump"}};
  const auto c = expand(with_base(ordered_json::parse(R"({"campaign": "t", "vary": {"contact.mu": [0.1, 0.3]}})"), base),
                        "/data/study/campaign.json");
  const io::Schema schema = scenarios::ScenarioRegistry::find("silo")->schema();
  for (const auto& k : c.cases) {
    // Every key of the scene's schema is there, defaults resolved: the file needs nothing else.
    for (const auto& key : schema.keys())
      EXPECT_FALSE(scene_value(k.scene, key.path).is_null() && !key.nullable) << key.path;
    EXPECT_EQ(k.scene["packing"]["file"], "/data/study/packings/settled.dump");
    EXPECT_EQ(k.scene["seed"].get<long long>(), seed_from_id(k.id));
  }
  EXPECT_TRUE(c.seed_derived);
  EXPECT_NE(c.cases[0].scene["seed"], c.cases[1].scene["seed"]);
  // A seed the campaign gives is kept.
  auto seeded = quick_silo();
  seeded["seed"] = 7;
  const auto s = expand(with_base(ordered_json::parse(R"({"campaign": "t", "vary": {"contact.mu": [0.1, 0.3]}})"), seeded));
  EXPECT_FALSE(s.seed_derived);
  for (const auto& k : s.cases) EXPECT_EQ(k.scene["seed"], 7);
}

TEST(CampaignExpansion, ABaseSceneFileIsReadRelativeToTheCampaign) {
  const std::string dir = fresh_folder("campaign-base-file");
  write_json_file(dir + "/scenes", "silo.json", quick_silo());
  const std::string file =
      write_json_file(dir, "c.json", json::parse(R"({"campaign": "t", "base": "scenes/silo.json",
                                                     "vary": {"drain.friction": [0.2, 0.4]}})"));
  const auto c = expand_campaign(read_campaign_file(file));
  ASSERT_EQ(c.cases.size(), 2u);
  EXPECT_EQ(c.cases[1].scene["drain"]["friction"], 0.4);
  EXPECT_EQ(c.cases[1].scene["particles"]["count"], 150);
}

TEST(CampaignExpansion, TheSameCampaignGivesTheSameFiles) {
  const auto campaign = with_base(ordered_json::parse(R"({"campaign": "t",
      "vary": {"contact.mu": [0.1, 0.3], "shear.angular_velocity": [0.05, 0.1]}})"),
                                  tiny_couette());
  const std::string a = fresh_folder("campaign-determinism-a"), b = fresh_folder("campaign-determinism-b");
  const auto first = expand(campaign), second = expand(campaign);
  write_scenes(first, {a});
  write_scenes(second, {b});
  for (const auto& k : first.cases)
    EXPECT_TRUE(read_text(a + "/scenes/" + k.id + ".json") == read_text(b + "/scenes/" + k.id + ".json")) << k.id;
  auto without_folder = [](json m) {
    m.erase("folder");
    return m;
  };
  EXPECT_EQ(without_folder(campaign_manifest(first, {a})), without_folder(campaign_manifest(second, {b})));
  // A scene file read back is the scene: it runs as it was expanded.
  const auto reloaded = scenarios::load_scene_file(a + "/scenes/" + first.cases[0].id + ".json");
  EXPECT_EQ(reloaded.config.json(), first.cases[0].scene);
}

}  // namespace
}  // namespace sfrdem::testing
