// The wide quasi-2D draining silo of the thesis (docs/physics/dem.md §4): walls at x = +-W, periodic y, a floor
// with a slot orifice -a < x < a opened at t = 0; particles that leave are deleted. Measures the
// downward-velocity profile v_z(x) at several heights by the displacement method (in situ, or from
// the snapshot files), the mean-square width against height, and the flow rate.
#include "engine/boundaries.hpp"
#include "measure/displacement_profiles.hpp"
#include "measure/flow_rate_profile.hpp"
#include "measure/profile_serialization.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "io/engine_config.hpp"
#include "io/json_path.hpp"
#include "io/snapshot_file.hpp"
#include "scenarios/chapter_scene.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "scenarios/comparison/silo_comparison.hpp"
#include "scenarios/packing/sphere_placer.hpp"
#include "scenarios/scene_schema.hpp"
#include "scenarios/state_fields.hpp"
#include "scenarios/silo/silo_reporting.hpp"
#include "sfr/profile_fits.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace sfrdem::scenarios {
namespace {

namespace fs = std::filesystem;
using io::Range;

io::Schema silo_schema() {
  io::Schema s = io::engine_schema();
  s.include(packing_schema(378.0, 130.0, 112.0));
  s.include(output_schema());
  s.include(sfr_schema());
  s.integer("seed", 1, Range::at_least(0), "random seed of the packing");
  s.number("geometry.half_width", 75.0, "d", Range::positive(), "side walls at x = -W and x = +W");
  s.number("geometry.depth", 8.0, "d", Range::positive(), "periodic width in y");
  s.number("geometry.orifice_half_width", 3.0, "d", Range::positive(), "the orifice is -a < x < a across all y");
  s.number("geometry.wall_friction", 0.5, "", Range::non_negative(), "friction of the side walls and the floor");
  s.integer("particles.count", 90000, Range::at_least(1), "number of particles");
  s.number("particles.diameter", 1.0, "d", Range::positive(), "particle diameter");
  s.number("particles.density", 6.0 / M_PI, "m/d^3", Range::positive(), "solid density (6/pi: m = 1)");
  s.number("drain.friction", 0.3, "", Range::non_negative(),
           "particle friction from the opening of the orifice on (contact.mu is used while filling; docs/physics/dem.md D4)");
  s.number("drain.duration", 200.0, "tau", Range::positive(), "drainage time after the orifice opens");
  s.number("drain.delete_below", -1.0, "d", Range::any(), "particles whose centre falls below this height are deleted");
  s.boolean("drain.reinsert", false,
            "put every deleted particle back at the top (a separate, labelled study; the thesis does not)");
  s.number("measure.snapshot_every", 2.0, "tau", Range::positive(), "time between the frames of the displacement method");
  s.number("measure.window_start", 120.0, "tau", Range::non_negative(), "steady window, from the opening");
  s.number("measure.window_end", 200.0, "tau", Range::positive(), "end of the steady window, from the opening");
  s.integer("measure.blocks", 0, Range::at_least(0),
            "time blocks of the window (0: one per pair of frames); errors are the blocked jackknife over them");
  s.number_list("measure.heights", std::vector<double>{10.0, 30.0}, "d", Range::positive(),
                "heights of the velocity profiles (slices |z - z0| < d/2)");
  s.number_list("measure.width_heights", std::vector<double>{5, 10, 15, 20, 25, 30, 35, 40, 45, 50}, "d",
                Range::positive(), "heights of the mean-square width against height");
  s.number("measure.bin_width", 1.0, "d", Range::positive(), "bin width in x");
  s.boolean("measure.write_snapshots", true, "write the frames as binary snapshots in snapshots/");
  s.text("measure.from", "in_situ", {"in_situ", "snapshots"},
         "profiles from frames captured in memory or read back from the snapshot files (the same numbers)");
  return s;
}

class SiloScenario : public ChapterScene {
 public:
  explicit SiloScenario(const io::Config& c) : ChapterScene(c, "silo") {
    half_width_ = c.number("geometry.half_width");
    depth_ = c.number("geometry.depth");
    orifice_ = c.number("geometry.orifice_half_width");
    if (const double needed = minimum_allowed_image_distance(c.number("particles.diameter"), c.number("neighbor.skin"));
        depth_ < needed)
      c.error("geometry.depth", fmt::format("the periodic depth must be at least twice the sum of the diameter and "
                                            "the neighbour skin ({:.4g} d), or a particle would meet its own image",
                                            needed));
    if (orifice_ >= half_width_)
      c.error("geometry.orifice_half_width", "the orifice (half width " + std::to_string(orifice_) +
                                                 ") must be narrower than the silo (half width " +
                                                 std::to_string(half_width_) + ")");
    if (c.number("measure.window_end") <= c.number("measure.window_start"))
      c.error("measure.window_end", "must be later than measure.window_start");
    if (c.number("measure.window_end") > c.number("drain.duration") + 1e-9)
      c.error("measure.window_end", "lies beyond drain.duration");
    check_frame_count(c, "measure.snapshot_every", c.number("measure.snapshot_every"), c.number("drain.duration"),
                      "the drain");
    if (c.integer("measure.blocks") > kMostFrames) c.error("measure.blocks", "must be at most 100000");
    if (c.text("measure.from") == "snapshots" && !c.boolean("measure.write_snapshots"))
      c.error("measure.from", "snapshots needs measure.write_snapshots");
    if (c.number("packing.pour.z_hi") <= c.number("packing.pour.z_lo"))
      c.error("packing.pour.z_hi", "must be above packing.pour.z_lo");
    std::set<double> h;
    for (const char* key : {"measure.heights", "measure.width_heights"})
      for (double z : c.numbers(key)) {
        // A slice |z - z0| < d/2 must be wider than zero in floating point.
        if (!(z + 0.5 > z - 0.5)) c.error(key, "height " + std::to_string(z) + " d is too large to hold a slice of 1 d");
        h.insert(z);
      }
    heights_.assign(h.begin(), h.end());
    try {
      profiles_ = std::make_unique<SiloVelocityProfiles>(profile_settings(0.0));
    } catch (const std::invalid_argument& e) {
      c.error("measure", e.what());
    }
  }

 protected:
  void build(Simulation& sim) override {
    const io::ContactInput contact = io::contact_input(config());
    io::ContactInput wall_contact = contact;
    wall_contact.coefficients.mu = config().number("geometry.wall_friction");
    const ContactCoefficients wall = io::engine_coefficients(wall_contact, /*wall=*/true);
    auto plane = [&](const std::string& name, Vec3 point, Vec3 normal) {
      Wall w;
      w.name = name;
      PlaneWall p;
      p.point = point;
      p.normal = normal;
      w.shape = p;
      w.coefficients = wall;
      return w;
    };
    sim.add_wall(plane("left wall", Vec3(-half_width_, 0, 0), Vec3::UnitX()));
    sim.add_wall(plane("right wall", Vec3(half_width_, 0, 0), -Vec3::UnitX()));
    Wall floor = plane("floor", Vec3::Zero(), Vec3::UnitZ());
    auto& shape = std::get<PlaneWall>(floor.shape);
    shape.hole = PlaneWall::Hole::slot;
    shape.slot_across = Vec3::UnitX();
    shape.hole_half_width = orifice_;
    shape.hole_open = false;  // closed while filling; opened at t = 0 of the drain
    floor_ = sim.walls().size();
    sim.add_wall(floor);
    sim.boundaries().set_periodic_box(Vec3(-half_width_, 0, -1e9), Vec3(half_width_, depth_, 1e9), {false, true, false});
  }

  FillRegion fill_region() const override {
    FillRegion r;
    r.shape = FillRegion::Shape::box;
    r.x_lo = -half_width_;
    r.x_hi = half_width_;
    r.y_lo = 0.0;
    r.y_hi = depth_;
    r.periodic_y = true;
    r.z_lo = 0.0;
    return r;
  }
  std::uint64_t particle_count() const override { return static_cast<std::uint64_t>(config().integer("particles.count")); }
  std::pair<Vec3, Vec3> dump_box() const override {
    return {Vec3(-half_width_, 0, config().number("drain.delete_below") - 1.0),
            Vec3(half_width_, depth_, std::max(config().number("packing.pour.z_hi"), 10.0))};
  }

  void run_scene_phases(Simulation& sim, SceneRun& run) override {
    if (phase() == kFirstScenePhase) {  // opening the orifice
      t_open_ = sim.time();
      sim.set_pair_friction(config().number("drain.friction"));
      profiles_ = std::make_unique<SiloVelocityProfiles>(profile_settings(t_open_));
      next_frame_ = t_open_;
      next_flow_record_ = t_open_;
      set_phase(kDrain);
      spdlog::info("silo: orifice open at t = {:.2f} tau; draining for {} tau", t_open_, config().number("drain.duration"));
    }
    sim.set_hole_open(floor_, true);
    if (phase() == kDrain) {
      if (config().boolean("measure.write_snapshots")) fs::create_directories(fs::path(output_dir()) / "snapshots");
      const double every = config().number("measure.snapshot_every");
      const double below = config().number("drain.delete_below");
      const bool reinsert = config().boolean("drain.reinsert");
      const auto check_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(0.01 / sim.dt()));
      run.advance("drain", t_open_ + config().number("drain.duration"), [&] {
        if (sim.step_count() % check_every == 0) delete_fallen(sim, below, reinsert);
        if (sim.time() >= next_frame_ - 0.5 * sim.dt()) {
          if (config().boolean("measure.write_snapshots"))
            io::write_snapshot((fs::path(output_dir()) / "snapshots" / fmt::format("snapshot.{:09d}.bin", sim.step_count())).string(),
                               io::snapshot_of(sim, false));
          if (config().text("measure.from") == "in_situ") profiles_->add_frame(capture_positions(sim));
          next_frame_ += every;
        }
        if (sim.time() >= next_flow_record_ - 0.5 * sim.dt()) {
          flow_.record(sim.time() - t_open_, sim.removed_count());
          next_flow_record_ += 0.5;
        }
        after_step(sim);
      }, {}, [&] {
        const std::uint64_t to_check = check_every - sim.step_count() % check_every;
        return std::min({to_check, quiet_steps(sim), SceneRun::steps_clear_of(sim, next_frame_),
                         SceneRun::steps_clear_of(sim, next_flow_record_)});
      });
      set_phase(kDone);
    }
  }

  // The drain's checkpointed fields, listed once (scenarios/state_fields.hpp).
  template <class Fields, class Self>
  static void drain_fields(Fields& f, Self& s) {
    f.f64(s.t_open_);
    f.f64(s.next_frame_);
    f.f64(s.next_flow_record_);
    f.u64(s.reinserted_);
    f.u64_through([&] { return s.reinsert_random_.state(); }, [&](auto state) { s.reinsert_random_.set_state(state); });
    // Its bins follow from the opening time, read just above.
    f.remade(s.profiles_, [&] { return std::make_unique<SiloVelocityProfiles>(s.profile_settings(s.t_open_)); });
    f.object(s.flow_);
  }
  void save_scene_state(std::ostream& out) const override {
    SceneFieldsOut fields{out};
    drain_fields(fields, *this);
  }
  void load_scene_state(std::istream& in) override {
    SceneFieldsIn fields(in, "checkpoint (silo)");
    drain_fields(fields, *this);
  }

  void write_results(const std::string& dir, nlohmann::json& results) override;
  void restore_for_remeasure(const std::string& run_dir, const nlohmann::json& results) override {
    const nlohmann::json& silo = results.value("silo", nlohmann::json::object());
    t_open_ = silo.value("orifice_opened_at", 0.0);
    reinserted_ = silo.value("reinserted", std::uint64_t{0});
    // The discharge: the run's own record of it, or for frames from elsewhere the particles missing
    // from each frame (deletion without reinsertion).
    flow_ = FlowRateSeries{};
    flow_from_frames_ = run_dir.empty();
    if (flow_from_frames_) return;
    const io::CsvTable table = io::CsvTable::read((fs::path(run_dir) / "flow_rate.csv").string());
    const auto times = table.column("time_since_opening"), removed = table.column("removed");
    for (std::size_t k = 0; k < times.size(); ++k) flow_.record(times[k], static_cast<std::uint64_t>(std::llround(removed[k])));
  }

 private:
  static constexpr int kDrain = kFirstScenePhase + 1, kDone = kFirstScenePhase + 2;

  SiloProfileSettings profile_settings(double t_open) const {
    SiloProfileSettings s;
    const double w0 = config().number("measure.window_start"), w1 = config().number("measure.window_end");
    const long long given = config().integer("measure.blocks");
    const int per_pair = std::max(1, static_cast<int>(std::lround((w1 - w0) / config().number("measure.snapshot_every"))));
    s.window = {t_open + w0, t_open + w1, given > 0 ? static_cast<int>(given) : per_pair};
    s.heights = heights_;
    s.x_lo = -half_width_;
    s.x_hi = half_width_;
    s.bin_width = config().number("measure.bin_width");
    return s;
  }

  void delete_fallen(Simulation& sim, double below, bool reinsert) {
    const auto& p = sim.particles();
    std::uint64_t fallen = 0;
    sim.remove_where([&](std::size_t i) {
      const bool out = p.group[i] == Group::mobile && p.x[i].z() < below;
      fallen += out;
      return out;
    });
    if (!reinsert || fallen == 0) return;
    // Back at rest in a slab just above the bed's surface: the highest particle moving slower than
    // 1 d/tau (falling reinserted ones are faster and would lift the slab for ever), clear of
    // everything already there and of each other.
    const double d = config().number("particles.diameter");
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.v[i].squaredNorm() < 1.0) top = std::max(top, p.x[i].z());
    FillRegion slab = fill_region();
    slab.z_lo = top + 1.0;
    slab.z_hi = top + 4.0;
    SpherePlacer placer(d);
    placer.set_periodic_y(0.0, depth_);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z() > slab.z_lo - d) placer.add(p.x[i]);
    std::uint64_t placed = 0;
    for (std::uint64_t k = 0; k < fallen; ++k)
      for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec3 x = slab.random_point(reinsert_random_, 0.5 * d);
        if (!placer.free_at(x)) continue;
        placer.add(x);
        ParticleState q;
        q.x = x;
        q.radius = 0.5 * d;
        q.mass = config().number("particles.density") * M_PI / 6.0 * d * d * d;
        sim.insert(q);
        ++placed;
        break;
      }
    reinserted_ += placed;
    // Particles that find no place (the slab is full) stay counted as removed, and the log says so.
    if (placed < fallen)
      spdlog::warn("silo: {} of {} particles leaving the orifice found no free place above the bed and were not reinserted",
                   fallen - placed, fallen);
  }

  double half_width_, depth_, orifice_;
  std::vector<double> heights_;
  std::size_t floor_ = 0;
  double t_open_ = 0.0, next_frame_ = 0.0, next_flow_record_ = 0.0;
  std::uint64_t reinserted_ = 0;
  Random reinsert_random_{12345};
  std::unique_ptr<SiloVelocityProfiles> profiles_;
  FlowRateSeries flow_;
  bool flow_from_frames_ = false;
};

void SiloScenario::write_results(const std::string& dir, nlohmann::json& results) {
  if (config().text("measure.from") == "snapshots") {
    // The same accumulator, fed from the files: frames in time order.
    profiles_ = std::make_unique<SiloVelocityProfiles>(profile_settings(t_open_));
    std::size_t first_count = 0;
    for_each_frame([&](PositionFrame f) {
      if (flow_from_frames_ && f.time >= t_open_ - 1e-9) {
        if (flow_.records().empty()) first_count = f.size();
        flow_.record(f.time - t_open_, first_count - std::min(first_count, f.size()));
      }
      profiles_->add_frame(std::move(f));
    });
  }
  io::CsvTable profile_table({"z", "x", "v_down", "uncertainty", "samples"});
  const auto width_heights = config().numbers("measure.width_heights");
  const auto shown = config().numbers("measure.heights");
  SiloMeasurement measured{half_width_, orifice_, packing().bed_height, heights_, {}, {}, profiles_->blocks(),
                           [&](std::size_t h, int first, int last) {
                             return profiles_->velocity_profile(h, {0, profiles_->blocks()}, {first, last});
                           }};
  for (std::size_t h = 0; h < heights_.size(); ++h) {
    const double z = heights_[h];
    measured.profiles.push_back(profiles_->velocity_profile(h));
    measured.in_width_line.push_back(std::find(width_heights.begin(), width_heights.end(), z) != width_heights.end());
    const sfr::Profile& v = measured.profiles.back();
    if (std::find(shown.begin(), shown.end(), z) != shown.end())
      for (std::size_t k = 0; k < v.size(); ++k)
        profile_table.add_row({z, v.position[k], v.value[k], v.uncertainty.empty() ? NAN : v.uncertainty[k], v.samples[k]});
  }
  profile_table.write((fs::path(dir) / "profiles.csv").string());
  const nlohmann::json comparison = compare_silo(config(), measured, dir);

  // W^2 against height, as the comparison measured it.
  io::CsvTable width_table({"z", "width2", "width2_uncertainty"});
  nlohmann::json heights = nlohmann::json::array();
  for (std::size_t h = 0; h < heights_.size(); ++h) {
    if (!measured.in_width_line[h]) continue;
    const nlohmann::json& row = comparison["heights"][h];
    width_table.add_row({heights_[h], io::number_at(row, "/width2_dem"), io::number_at(row, "/width2_dem_uncertainty")});
    heights.push_back({{"z", heights_[h]},
                       {"width2", row["width2_dem"]},
                       {"width2_uncertainty", row["width2_dem_uncertainty"]},
                       {"width2_uncertainty_plateau", row["width2_dem_uncertainty_plateau"]}});
  }
  width_table.write((fs::path(dir) / "width.csv").string());
  io::CsvTable flow_table({"time_since_opening", "removed"});
  for (const auto& r : flow_.records()) flow_table.add_row({r.time, static_cast<double>(r.removed)});
  flow_table.write((fs::path(dir) / "flow_rate.csv").string());

  nlohmann::json out;
  out["orifice_opened_at"] = t_open_;
  const double w0 = config().number("measure.window_start"), w1 = config().number("measure.window_end");
  FlowRate rate;
  rate.rate = rate.standard_error = NAN;
  try {
    rate = flow_.rate(w0, w1);
  } catch (const std::exception& e) {
    spdlog::warn("silo: no flow rate: {}", e.what());
  }
  out["flow_rate"] = {{"rate", rate.rate},
                      {"uncertainty", rate.standard_error},
                      {"uncertainty_plateau", rate.plateau},
                      {"window", {w0, w1}}};
  if (comparison.contains("dem")) out.update(comparison["dem"]);
  out["heights"] = heights;
  out["pairs_used"] = profiles_->statistics().pairs_used;
  out["reinserted"] = reinserted_;
  results["silo"] = out;
  io::write_atomically((fs::path(dir) / "comparison.json").string(), [&](std::ostream& o) {
    o << nlohmann::json{{"scene", "silo"}, {"inputs", config().json()}, {"comparison", comparison}, {"dem", out}}.dump(2)
      << "\n";
  });
  results["comparison"] = comparison;
  write_run_report(dir, "silo", kSiloPlotScript, comparison,
                   [&](std::ostream& md, bool plotted) { silo_run_findings(md, comparison, results, plotted); });
  spdlog::info("silo: flow rate {:.1f} +- {:.1f} /tau in the window; W^2 slope {:.3f} d", rate.rate, rate.standard_error,
               io::number_at(out, "/width2_slope"));
}

const ScenarioRegistration registration{{
    "silo",
    "the thesis's wide quasi-2D draining silo: pour or generate a packing, open a slot orifice, measure v_z(x) and W^2(z)",
    silo_schema,
    [](const io::Config& config) { return std::make_unique<SiloScenario>(config); },
    [](const io::Config& c) {
      const double n = static_cast<double>(c.integer("particles.count")), dt = c.number("time.dt");
      // A pour holds half the particles on average; about a tenth drains out by the end of the drain.
      const double fill = c.text("packing.method") == "pour" ? 0.5 * n / c.number("packing.pour.rate") : 0.0;
      return (packing_tau(c, n, 2.0 * c.number("geometry.half_width") * c.number("geometry.depth")) - fill) * n / dt +
             fill * 0.5 * n / dt + 0.9 * c.number("drain.duration") * n / dt;
    },
    {"drain.", "measure.", "sfr.", "output."},
    {},
    silo_reporting(),
}};

}  // namespace
}  // namespace sfrdem::scenarios
