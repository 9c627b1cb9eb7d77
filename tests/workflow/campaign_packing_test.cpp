// Packing sharing: cases that differ only in keys read after the packing (the Couette's shear.*, the
// silo's drain.*, measure.*, sfr.*, output.*) start from the packing of the first of them; any other
// difference (friction, geometry, a fixed seed, the law) gives each case its own.
#include "expand_campaign.hpp"
#include "program_support.hpp"
#include "scene_fixtures.hpp"

#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/campaign_folder.hpp"
#include "workflow/campaign/packing_sharing.hpp"
#include "scenarios/scenario.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

using namespace workflow::campaign;
using nlohmann::json;
using nlohmann::ordered_json;

std::vector<std::string> makers(const Campaign& c) {
  std::vector<std::string> out;
  for (const auto& k : c.cases) out.push_back(k.packing_from);
  return out;
}

TEST(CampaignPacking, ShearRatesShareOnePacking) {
  const auto c = expand_with_base(tiny_couette(), R"({"vary": {"shear.angular_velocity": [0.05, 0.1, 0.2]},
                                            "cases": [{"name": "a", "measure.blocks": 2}, {"name": "b"}]})");
  ASSERT_EQ(c.cases.size(), 6u);
  const CampaignCase& maker = c.cases[0];
  EXPECT_TRUE(maker.packing_from.empty());
  EXPECT_EQ(maker.packing_users.size(), 5u);
  EXPECT_EQ(maker.scene["packing"]["method"], "generate");
  EXPECT_EQ(maker.scene["packing"]["save"], true);
  for (std::size_t k = 1; k < c.cases.size(); ++k) {
    const CampaignCase& user = c.cases[k];
    EXPECT_EQ(user.packing_from, maker.id);
    EXPECT_EQ(user.scene["packing"]["method"], "file");
    EXPECT_EQ(user.scene["packing"]["file"], "../cases/" + maker.id + "/packing.dump");
    EXPECT_EQ(user.scene["seed"], maker.scene["seed"]);
    // Reading a packing costs less than making one.
    EXPECT_LT(user.particle_steps, maker.particle_steps) << user.id;
  }
  // The manifest records who makes which packing.
  const json m = campaign_manifest(c, {"/tmp/sfrdem-campaign/out"});
  ASSERT_EQ(m["shared_packings"].size(), 1u);
  EXPECT_EQ(m["shared_packings"][0]["made_by"], maker.id);
  EXPECT_EQ(m["shared_packings"][0]["file"], "cases/" + maker.id + "/packing.dump");
  EXPECT_EQ(m["shared_packings"][0]["used_by"].size(), 6u);
  EXPECT_EQ(m["cases"][3]["packing_from"], maker.id);
}

// A poured packing may be filled from further in than the kept annulus (geometry.fill_inner_radius);
// the cases that read it from the maker's file must not carry that key, which a file packing refuses.
TEST(CampaignPacking, CasesReadingAPouredPackingDropItsPourOnlyKeys) {
  json base = tiny_couette();
  base["packing"] = {{"method", "pour"}, {"settle_time", 1}};
  base["geometry"]["fill_inner_radius"] = 4;
  const auto c = expand_with_base(base, R"({"vary": {"shear.angular_velocity": [0.05, 0.1]}})");
  ASSERT_EQ(c.cases.size(), 2u);
  EXPECT_EQ(c.cases[0].scene["geometry"]["fill_inner_radius"], 4);
  EXPECT_EQ(c.cases[1].packing_from, c.cases[0].id);
  EXPECT_TRUE(c.cases[1].scene["geometry"]["fill_inner_radius"].is_null());
  for (const auto& k : c.cases)
    EXPECT_NO_THROW(scenarios::ScenarioRegistry::find("couette")->make(io::Config(k.scene, k.id + ".json"))) << k.id;
}

TEST(CampaignPacking, EachFrictionGetsItsOwnPacking) {
  const auto c = expand_with_base(tiny_couette(), R"({"vary": {"contact.mu": [0.1, 0.3, 0.5]}})");
  EXPECT_EQ(makers(c), (std::vector<std::string>{"", "", ""}));
  for (const auto& k : c.cases) EXPECT_EQ(k.scene["packing"]["method"], "generate");
  // So the friction sweep with a shear-rate study inside it has one packing per friction.
  const auto d = expand_with_base(tiny_couette(), R"({"vary": {"contact.mu": [0.1, 0.3], "shear.angular_velocity": [0.05, 0.1]}})");
  EXPECT_EQ(makers(d), (std::vector<std::string>{"", "mu-0.1_angular_velocity-0.05", "", "mu-0.3_angular_velocity-0.05"}));
}

TEST(CampaignPacking, GeometryLawAndFixedSeedsKeepPackingsApart) {
  EXPECT_EQ(makers(expand_with_base(tiny_couette(), R"({"vary": {"geometry.outer_radius": [14.5, 15]}})")),
            (std::vector<std::string>{"", ""}));
  EXPECT_EQ(makers(expand_with_base(tiny_couette(), R"({"vary": {"contact.law": ["hertz", "hooke"]}})")),
            (std::vector<std::string>{"", ""}));
  EXPECT_EQ(makers(expand_with_base(tiny_couette(), R"({"vary": {"seed": [1, 2]}})")), (std::vector<std::string>{"", ""}));
  // A fixed seed shared by all still shares.
  auto seeded = tiny_couette();
  seeded["seed"] = 3;
  EXPECT_EQ(makers(expand_with_base(seeded, R"({"vary": {"shear.angular_velocity": [0.05, 0.1]}})")),
            (std::vector<std::string>{"", "angular_velocity-0.05"}));
}

TEST(CampaignPacking, SiloSharesAcrossDrainingNotAcrossFilling) {
  // drain.friction applies from the opening of the orifice; contact.mu is the filling friction.
  EXPECT_EQ(makers(expand_with_base(quick_silo(), R"({"vary": {"drain.friction": [0.3, 0.5], "measure.bin_width": [0.5, 1]}})")),
            (std::vector<std::string>{"", "friction-0.3_bin_width-0.5", "friction-0.3_bin_width-0.5",
                                      "friction-0.3_bin_width-0.5"}));
  EXPECT_EQ(makers(expand_with_base(quick_silo(), R"({"vary": {"contact.mu": [0.3, 0.5]}})")), (std::vector<std::string>{"", ""}));
  EXPECT_EQ(makers(expand_with_base(quick_silo(), R"({"vary": {"geometry.orifice_half_width": [1, 1.5]}})")),
            (std::vector<std::string>{"", ""}));
}

TEST(CampaignPacking, ScenesWithoutAPackingPhaseOrAlreadyFromAFileNeverShare) {
  auto from_file = quick_silo();
  from_file["packing"] = {{"method", "file"}, {"file", "/data/settled.dump"}};
  const auto c = expand_with_base(from_file, R"({"vary": {"drain.friction": [0.3, 0.5]}})");
  EXPECT_EQ(makers(c), (std::vector<std::string>{"", ""}));
  for (const auto& k : c.cases) EXPECT_EQ(k.scene["packing"]["file"], "/data/settled.dump");
  const json box = json::parse(R"({"scenario": "box", "run": {"steps": 10}})");
  EXPECT_EQ(makers(expand_with_base(box, R"({"vary": {"time.dt": [1e-4, 2e-4]}})")), (std::vector<std::string>{"", ""}));
  EXPECT_TRUE(post_packing_prefixes("box").empty());
}

}  // namespace
}  // namespace sfrdem::testing
