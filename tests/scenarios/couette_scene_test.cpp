// The Couette scene end to end on a tiny 60 degree wedge: frozen particles never move, driven ones
// turn rigidly at omega, the wedge keeps every particle, and omega(r) decays away from the inner wall.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include "io/lammps_files.hpp"

#include <gtest/gtest.h>

#include <map>

namespace sfrdem::testing {
namespace {

class TinyCouette : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { outcome_ = new SceneOutcome(run_scene(tiny_couette(), fresh_folder("tiny-couette"))); }
  static void TearDownTestSuite() { delete outcome_; }
  static SceneOutcome* outcome_;

  // Dumps taken after shearing began, in time order.
  static std::vector<io::LammpsParticles> shear_dumps() {
    const double t0 = outcome_->manifest["results"]["couette"]["shear_started_at"];
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(outcome_->dir + "/dump")) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    std::vector<io::LammpsParticles> dumps;
    for (const auto& f : files) {
      auto d = io::read_lammps_dump(f);
      if (d.timestep * 2e-4 > t0 + 1e-6) dumps.push_back(std::move(d));
    }
    return dumps;
  }
};
SceneOutcome* TinyCouette::outcome_ = nullptr;

std::map<std::uint64_t, std::pair<int, Vec3>> by_id(const io::LammpsParticles& d) {
  std::map<std::uint64_t, std::pair<int, Vec3>> m;
  for (std::size_t k = 0; k < d.particles.size(); ++k) m[d.particles[k].id] = {d.type[k], d.particles[k].x};
  return m;
}

TEST_F(TinyCouette, FrozenParticlesNeverMoveAndDrivenOnesTurnRigidly) {
  const auto dumps = shear_dumps();
  ASSERT_GE(dumps.size(), 3u);
  const auto first = by_id(dumps.front()), last = by_id(dumps.back());
  const double dt_shear = (dumps.back().timestep - dumps.front().timestep) * 2e-4;
  const double wedge = M_PI / 3.0;
  int frozen = 0, driven = 0;
  for (const auto& [id, a] : first) {
    const auto it = last.find(id);
    ASSERT_NE(it, last.end()) << "particle " << id << " vanished";
    const Vec3 xa = a.second, xb = it->second.second;
    EXPECT_EQ(a.first, it->second.first) << "groups are fixed at the start of shearing";
    if (a.first == 2) {  // type = 1 + group: 2 frozen
      ++frozen;
      EXPECT_EQ(xa, xb) << "frozen particle " << id << " moved";
    } else if (a.first == 3) {  // driven
      ++driven;
      // Rigid rotation about the axis at omega: the radius and height are kept to rounding, and the
      // angle advances by omega t modulo the wedge (remaps turn it by a whole wedge).
      EXPECT_NEAR(std::hypot(xa.x(), xa.y()), std::hypot(xb.x(), xb.y()), 1e-12);
      EXPECT_NEAR(xa.z(), xb.z(), 1e-12);
      const double turned = std::atan2(xb.y(), xb.x()) - std::atan2(xa.y(), xa.x());
      const double residual = std::remainder(turned - 0.1 * dt_shear, wedge);
      EXPECT_NEAR(residual, 0.0, 1e-9) << "driven particle " << id;
    }
  }
  EXPECT_GT(frozen, 20);
  EXPECT_GT(driven, 20);
}

TEST_F(TinyCouette, WedgeKeepsEveryParticleInsideIt) {
  const auto& c = outcome_->manifest["results"]["couette"];
  const double kept = c["mobile"].get<double>() + c["driven"].get<double>() + c["frozen"].get<double>();
  EXPECT_EQ(outcome_->manifest["results"]["particles"].get<double>(), kept);  // none lost or duplicated
  for (const auto& d : shear_dumps()) {
    EXPECT_EQ(static_cast<double>(d.particles.size()), kept);
    for (const auto& p : d.particles) {
      double theta = std::atan2(p.x.y(), p.x.x());
      if (theta < -M_PI / 2) theta += 2 * M_PI;
      // Particles are remapped at rebuilds, so they overstep a face by less than half the skin.
      const double r = std::hypot(p.x.x(), p.x.y());
      EXPECT_GT(theta * r, -0.05 - 1e-9) << p.id;
      EXPECT_LT((theta - M_PI / 3.0) * r, 0.05 + 1e-9) << p.id;
    }
  }
}

TEST_F(TinyCouette, AngularVelocityDecaysAwayFromTheInnerWall) {
  const auto rows = read_csv(outcome_->dir + "/profiles.csv");  // slice_lo, slice_hi, r, omega/omega_w, ...
  std::vector<std::pair<double, double>> profile;
  for (const auto& r : rows)
    if (r[0] == 1 && r[1] == 3.5) profile.push_back({r[2], r[3]});
  ASSERT_EQ(profile.size(), 10u);  // d/2 bins over 10 < r < 15
  EXPECT_GT(profile.front().second, 0.5);                         // next to the driven band
  EXPECT_GT(profile.front().second, 20.0 * std::fabs(profile.back().second));  // next to the frozen layer
  // Decaying: each 1 d step outwards (two bins) lowers omega, as far as the noise lets us see.
  for (std::size_t k = 2; k < 6; ++k) EXPECT_LT(profile[k].second, profile[k - 2].second) << "r = " << profile[k].first;
  const double b = outcome_->manifest["results"]["couette"]["half_width"]["linear"]["half_width"];
  EXPECT_GT(b, 0.3);
  EXPECT_LT(b, 3.0);
}

}  // namespace
}  // namespace sfrdem::testing

namespace sfrdem::testing {
namespace {

// A wedge poured as the thesis pours its ring: the fill reaches in behind a temporary wall, at the
// ring's rate per area, and the carving takes the band out of the bulk.
TEST(CouettePour, AWedgeFillsInToItsFillRadiusAtTheRingsRatePerArea) {
  nlohmann::json scene = tiny_couette();
  scene["packing"] = {{"method", "pour"}, {"pour", {{"rate", 400}, {"z_lo", 8}, {"z_hi", 10}}}, {"settle_time", 2}};
  scene["geometry"]["fill_inner_radius"] = 4;
  scene["shear"]["duration"] = 1;
  scene["measure"] = {{"window_start", 0}, {"window_end", 1}, {"snapshot_every", 0.5}, {"slice_lo", 1},
                      {"slice_hi", 3.5}, {"height_slices", {1, 2}}, {"fit_lo", 11}, {"fit_hi", 14}};
  const SceneOutcome out = run_scene(scene, fresh_folder("couette-wedge-pour"));
  const auto& results = out.manifest["results"];
  // 4,600 spheres per full container of radius 17 d; the 60 degree wedge from 4 d holds (17^2 - 4^2) / 17^2 / 6
  // of its area: 724 spheres, poured at 400 times that share, 63 per tau (0.44 per d^2 per tau, near the
  // thesis's 0.38), so the last enters after 11.5 tau; then 2 tau of settling (insertions every 0.02 tau).
  const double share = (17.0 * 17.0 - 4.0 * 4.0) / (17.0 * 17.0) / 6.0;
  EXPECT_EQ(results["packing"]["particles"], 724);
  EXPECT_NEAR(results["packing"]["settled_at"].get<double>(), 724 / (400 * share) + 2.0, 0.05);
  // The particles between the fill radius and the core (r_in - band = 8 d) go at the carving.
  EXPECT_GT(results["couette"]["deleted_at_carving"].get<int>(), 50);
  EXPECT_EQ(results["couette"]["mobile"].get<int>() + results["couette"]["driven"].get<int>() +
                results["couette"]["frozen"].get<int>() + results["couette"]["deleted_at_carving"].get<int>(),
            724);
}

}  // namespace
}  // namespace sfrdem::testing

namespace sfrdem::testing {
namespace {

// A window of one pair of frames leaves the blocked jackknife nothing to leave out: the run still
// ends with its half-width, and its error is reported as unknown (null), not as a failed run.
TEST(CouetteShortWindow, AWindowTooShortForAnErrorStillEndsWithItsHalfWidth) {
  const nlohmann::json scene = with_one_frame_pair_window(tiny_couette(), 0.5);
  SceneOutcome out;
  ASSERT_NO_THROW(out = run_scene(scene, fresh_folder("couette-short-window")));
  const auto& comparison = out.manifest["results"]["comparison"];
  EXPECT_TRUE(comparison["half_width_dem"].is_number());
  EXPECT_TRUE(comparison["half_width_dem_uncertainty"].is_null());
}

}  // namespace
}  // namespace sfrdem::testing
