// The annular Couette shear cell of the thesis (docs/physics/dem.md §5): a packing in a cylindrical container on a
// frictionless floor is carved into a driven band r_in - 4d < r < r_in rotating rigidly at omega, a
// mobile gap, and a frozen rough layer r_out < r < r_out + 4d; the core is replaced by a static
// cylindrical wall. Measures omega(r)/omega by the displacement method, in the thesis's slice and in
// thin height slices. Optionally only a wedge of the ring is simulated, with rotationally periodic faces.
#include "engine/boundaries.hpp"
#include "measure/displacement_profiles.hpp"
#include "measure/profile_serialization.hpp"
#include "measure/transient.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "io/engine_config.hpp"
#include "io/json_path.hpp"
#include "io/snapshot_file.hpp"
#include "scenarios/chapter_scene.hpp"
#include "scenarios/comparison/couette_comparison.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/comparison/sfr_settings.hpp"
#include "scenarios/couette/couette_reporting.hpp"
#include "scenarios/scene_schema.hpp"
#include "scenarios/state_fields.hpp"
#include "sfr/profile_fits.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

namespace sfrdem::scenarios {
namespace {

namespace fs = std::filesystem;
using io::Range;

io::Schema couette_schema() {
  io::Schema s = io::engine_schema();
  s.include(packing_schema(4848.0, 48.0, 322.0));
  s.include(output_schema());
  s.include(sfr_schema());
  s.integer("seed", 1, Range::at_least(0), "random seed of the packing");
  s.number("geometry.container_radius", 64.0, "d", Range::positive(), "the cylindrical container the packing is poured into");
  s.number("geometry.inner_radius", 40.0, "d", Range::positive(), "r_in: the driven band ends here");
  s.number("geometry.outer_radius", 60.0, "d", Range::positive(), "r_out: the frozen layer starts here");
  s.number("geometry.band_thickness", 4.0, "d", Range::positive(), "the driven band is r_in - this < r < r_in");
  s.number("geometry.frozen_thickness", 4.0, "d", Range::positive(), "the frozen layer is r_out < r < r_out + this");
  s.number("geometry.wedge_angle", 360.0, "degrees", Range::left_open(0.0, 360.0),
           "simulate this angle of the ring with rotationally periodic faces (360: the full ring)");
  s.number("geometry.floor_friction", 0.0, "", Range::non_negative(), "friction of the floor (the thesis: frictionless)");
  s.nullable_number("geometry.fill_inner_radius", "d", Range::positive(),
                    "a poured packing fills in to this radius, behind a wall that goes at the carving, so that the "
                    "driven band is carved from the bulk as in the thesis's ring (a wedge cannot reach the axis); "
                    "null: the axis for the ring, r_in - band for a wedge");
  s.nullable_number("geometry.wall_friction", "", Range::non_negative(),
                    "friction of the container and the inner wall; null: contact.mu (the thesis)");
  s.integer("particles.count", 160000, Range::at_least(1),
            "particles of a full container (the thesis: 160,000); a wedge, or a generated packing that fills only "
            "the kept annulus, gets the same number per area");
  s.number("particles.diameter", 1.0, "d", Range::positive(), "particle diameter");
  s.number("particles.density", 6.0 / M_PI, "m/d^3", Range::positive(), "solid density (6/pi: m = 1)");
  s.number("shear.angular_velocity", 0.01, "1/tau", Range::positive(), "omega of the driven band");
  s.nullable_number("shear.duration", "tau", Range::positive(), "shearing time; null: 11/omega (1100 tau at 0.01)");
  s.nullable_number("measure.window_start", "tau", Range::non_negative(), "averaging window from the start of shearing; null: 5/omega");
  s.nullable_number("measure.window_end", "tau", Range::positive(), "end of the window; null: 11/omega");
  s.nullable_number("measure.snapshot_every", "tau", Range::positive(), "frame interval; null: 0.02/omega (2 tau at 0.01)");
  s.integer("measure.blocks", 0, Range::at_least(0),
            "time blocks of the window (0: one per pair of frames); errors are the blocked jackknife over them");
  s.nullable_number("measure.history_block", "tau", Range::positive(),
                    "b is also measured in blocks this long over the whole shear, to show the transient; null: 1/omega");
  s.number("measure.bin_width", 0.5, "d", Range::positive(), "radial bin width");
  s.number("measure.slice_lo", 3.0, "d", Range::any(), "measurement slice: slice_lo < z < slice_hi");
  s.number("measure.slice_hi", 8.0, "d", Range::any(), "top of the measurement slice");
  s.number_list("measure.height_slices", std::vector<double>{1, 3, 5, 7, 9}, "d", Range::any(),
                "bottoms of the 1 d thick slices of the height study");
  s.boolean("measure.write_snapshots", true, "write the frames as binary snapshots in snapshots/");
  s.text("measure.from", "in_situ", {"in_situ", "snapshots"},
         "profiles from frames captured in memory or read back from the snapshot files (the same numbers)");
  s.nullable_number("measure.fit_lo", "d", Range::positive(), "half-width fit window lo < r < hi; null: r_in + 5");
  s.nullable_number("measure.fit_hi", "d", Range::positive(), "null: min(r_in + 18, r_out - 2) (45 < r < 58 for 40/60)");
  return s;
}

double or_default(const io::Config& c, const std::string& key, double fallback) {
  return c.is_null(key) ? fallback : c.number(key);
}

class CouetteScenario : public ChapterScene {
 public:
  explicit CouetteScenario(const io::Config& c) : ChapterScene(c, "couette") {
    container_ = c.number("geometry.container_radius");
    r_in_ = c.number("geometry.inner_radius");
    r_out_ = c.number("geometry.outer_radius");
    band_ = c.number("geometry.band_thickness");
    frozen_ = c.number("geometry.frozen_thickness");
    omega_ = c.number("shear.angular_velocity");
    wedge_ = c.number("geometry.wedge_angle") * M_PI / 180.0;
    if (r_in_ >= r_out_) c.error("geometry.inner_radius", "r_in must be smaller than r_out");
    if (r_in_ - band_ <= 0.0) c.error("geometry.band_thickness", "the driven band would reach the axis");
    if (r_out_ + frozen_ > container_ + 1e-9)
      c.error("geometry.frozen_thickness", "the frozen layer would reach beyond the container");
    duration_ = or_default(c, "shear.duration", 11.0 / omega_);
    window_lo_ = or_default(c, "measure.window_start", 5.0 / omega_);
    window_hi_ = or_default(c, "measure.window_end", 11.0 / omega_);
    frame_every_ = or_default(c, "measure.snapshot_every", 0.02 / omega_);
    history_block_ = or_default(c, "measure.history_block", 1.0 / omega_);
    if (history_block_ < frame_every_ - 1e-9) c.error("measure.history_block", "is shorter than the frame interval");
    check_frame_count(c, "measure.snapshot_every", frame_every_, duration_, "the shear");
    if (c.integer("measure.blocks") > kMostFrames) c.error("measure.blocks", "must be at most 100000");
    if (window_hi_ <= window_lo_) c.error("measure.window_end", "must be later than the window start");
    if (window_hi_ > duration_ + 1e-9) c.error("measure.window_end", "lies beyond the shearing time");
    if (c.number("measure.slice_hi") <= c.number("measure.slice_lo")) c.error("measure.slice_hi", "must exceed slice_lo");
    if (c.text("measure.from") == "snapshots" && !c.boolean("measure.write_snapshots"))
      c.error("measure.from", "snapshots needs measure.write_snapshots");
    fit_lo_ = or_default(c, "measure.fit_lo", r_in_ + 5.0);
    fit_hi_ = or_default(c, "measure.fit_hi", std::min(r_in_ + 18.0, r_out_ - 2.0));
    if (!(fit_lo_ > r_in_ && fit_hi_ < r_out_ && fit_lo_ < fit_hi_))
      c.error("measure.fit_lo", "the fit window must lie inside the gap r_in < r < r_out");
    generated_ = c.text("packing.method") == "generate";
    // A wedge cannot hold the axis (a particle there would meet its own image), so in a wedge the
    // core is left out from the start, behind the inner wall, as a generated packing does anyway. A
    // packing read from a file brings its own core, or lack of one; the wall comes at the carving.
    core_excluded_ = generated_ || wedge_ < 2.0 * M_PI - 1e-12;
    fill_inner_ = core_excluded_ ? r_in_ - band_ : 0.0;
    if (!c.is_null("geometry.fill_inner_radius")) {
      const std::string key = "geometry.fill_inner_radius";
      if (c.text("packing.method") != "pour")
        c.error(key, "applies to poured packings only (generate fills the kept annulus, a file brings its own)");
      fill_inner_ = c.number(key);
      if (fill_inner_ > r_in_ - band_ + 1e-9) c.error(key, "must not exceed r_in - band (the core is deleted below it)");
    }
    // Closer to the axis a particle would meet its own periodic image across the wedge: the engine's
    // own rule, checked here so that it stops the run before anything is written.
    if (wedge_ < 2.0 * M_PI - 1e-12) {
      const double chord = 2.0 * fill_inner_ * std::sin(0.5 * std::min(wedge_, M_PI));
      const double needed = minimum_allowed_image_distance(c.number("particles.diameter"), c.number("neighbor.skin"));
      if (chord < needed)
        c.error(c.is_null("geometry.fill_inner_radius") ? "geometry.wedge_angle" : "geometry.fill_inner_radius",
                fmt::format("is too close to the axis for the wedge: the innermost particles (r = {:.4g} d) lie "
                            "{:.4g} d from their own periodic image; at least twice the sum of the diameter and the neighbour skin "
                            "({:.4g} d) is needed",
                            fill_inner_, chord, needed));
    }
    try {
      profiles_ = std::make_unique<CouetteVelocityProfiles>(profile_settings(0.0));
      history_ = std::make_unique<CouetteVelocityProfiles>(history_settings(0.0));
    } catch (const std::invalid_argument& e) {
      c.error("measure", e.what());
    }
  }

 protected:
  void build(Simulation& sim) override {
    const io::ContactInput contact = io::contact_input(config());
    auto wall_coefficients = [&](double mu) {
      io::ContactInput w = contact;
      w.coefficients.mu = mu;
      return io::engine_coefficients(w, /*wall=*/true);
    };
    const double mu_wall = or_default(config(), "geometry.wall_friction", contact.coefficients.mu);
    auto cylinder = [&](const std::string& name, double radius, CylinderWall::Side side) {
      Wall w;
      w.name = name;
      CylinderWall c;
      c.radius = radius;
      c.side = side;
      w.shape = c;
      w.coefficients = wall_coefficients(mu_wall);
      return w;
    };
    // A generated packing fills only the kept annulus, so the container closes at r_out + 4d.
    sim.add_wall(cylinder("container", generated_ ? r_out_ + frozen_ : container_, CylinderWall::Side::inside));
    Wall floor;
    floor.name = "floor";
    PlaneWall p;
    floor.shape = p;
    floor.coefficients = wall_coefficients(config().number("geometry.floor_friction"));
    sim.add_wall(floor);
    Wall inner = cylinder("inner wall", r_in_ - band_, CylinderWall::Side::outside);
    inner.enabled = fill_inner_ >= r_in_ - band_ - 1e-9;  // the thesis adds it when the core is deleted
    inner_wall_ = sim.walls().size();
    sim.add_wall(inner);
    if (fill_inner_ > 0.0 && !inner.enabled) {
      fill_wall_ = sim.walls().size();
      sim.add_wall(cylinder("fill wall", fill_inner_, CylinderWall::Side::outside));
    }
    if (wedge_ < 2.0 * M_PI - 1e-12) sim.boundaries().set_wedge(wedge_, Vec3::Zero());
  }


 public:
  FillRegion fill_region() const override {
    FillRegion r;
    r.shape = FillRegion::Shape::annulus;
    r.r_lo = fill_inner_;
    r.r_hi = generated_ ? r_out_ + frozen_ : container_;
    r.angle = wedge_ < 2.0 * M_PI - 1e-12 ? wedge_ : 2.0 * M_PI;
    r.z_lo = 0.0;
    return r;
  }

 public:
  double core() const { return r_in_ - band_; }
  double wedge_angle() const override { return wedge_ < 2.0 * M_PI - 1e-12 ? wedge_ : 0.0; }
  double rim() const { return r_out_ + frozen_; }
  // The rate is the thesis's for the whole container: a wedge or annulus gets the same rate per area.
  double pour_rate() const override {
    return config().number("packing.pour.rate") * fill_region().base_area() / (M_PI * container_ * container_);
  }
  std::uint64_t particle_count() const override {
    // The thesis's number per unit floor area, over the region filled.
    const double full = M_PI * container_ * container_;
    return static_cast<std::uint64_t>(std::llround(config().integer("particles.count") * fill_region().base_area() / full));
  }

 protected:
  std::pair<Vec3, Vec3> dump_box() const override {
    return {Vec3(-container_, -container_, -1.0), Vec3(container_, container_, config().number("packing.pour.z_hi") + 1.0)};
  }

  void run_scene_phases(Simulation& sim, SceneRun& run) override {
    if (phase() == kFirstScenePhase) {
      carve(sim);
      t_shear_ = sim.time();
      next_frame_ = t_shear_;
      profiles_ = std::make_unique<CouetteVelocityProfiles>(profile_settings(t_shear_));
      history_ = std::make_unique<CouetteVelocityProfiles>(history_settings(t_shear_));
      set_phase(kShear);
      run.checkpoint();
    }
    sim.set_wall_enabled(inner_wall_, true);
    if (fill_wall_) sim.set_wall_enabled(*fill_wall_, false);  // nothing is left behind it after the carving
    sim.driven_motion() = DrivenMotion{Vec3::Zero(), Vec3::UnitZ(), omega_, Vec3::Zero()};
    if (phase() == kShear) {
      if (config().boolean("measure.write_snapshots")) fs::create_directories(fs::path(output_dir()) / "snapshots");
      run.advance("shear", t_shear_ + duration_, [&] {
        if (sim.time() >= next_frame_ - 0.5 * sim.dt()) {
          if (config().boolean("measure.write_snapshots"))
            io::write_snapshot((fs::path(output_dir()) / "snapshots" / fmt::format("snapshot.{:09d}.bin", sim.step_count())).string(),
                               io::snapshot_of(sim, false));
          if (config().text("measure.from") == "in_situ") add_frame(capture_positions(sim));
          next_frame_ += frame_every_;
        }
        after_step(sim);
      }, {}, [&] { return std::min(quiet_steps(sim), SceneRun::steps_clear_of(sim, next_frame_)); });
      set_phase(kDone);
    }
  }

  // The shear's checkpointed fields, listed once (scenarios/state_fields.hpp).
  template <class Fields, class Self>
  static void shear_fields(Fields& f, Self& s) {
    f.f64(s.t_shear_);
    f.f64(s.next_frame_);
    f.u64(s.carved_.removed);
    f.u64(s.carved_.frozen);
    f.u64(s.carved_.driven);
    f.u64(s.carved_.mobile);
    // Their bins follow from the start of the shear, read just above.
    f.remade(s.profiles_, [&] { return std::make_unique<CouetteVelocityProfiles>(s.profile_settings(s.t_shear_)); });
    f.remade(s.history_, [&] { return std::make_unique<CouetteVelocityProfiles>(s.history_settings(s.t_shear_)); });
  }
  void save_scene_state(std::ostream& out) const override {
    SceneFieldsOut fields{out};
    shear_fields(fields, *this);
  }
  void load_scene_state(std::istream& in) override {
    SceneFieldsIn fields(in, "checkpoint (couette)");
    shear_fields(fields, *this);
  }

  void write_results(const std::string& dir, nlohmann::json& results) override;
  void restore_for_remeasure(const std::string&, const nlohmann::json& results) override {
    const nlohmann::json& c = results.value("couette", nlohmann::json::object());
    t_shear_ = c.value("shear_started_at", 0.0);
    carved_ = {c.value("deleted_at_carving", std::uint64_t{0}), c.value("frozen", std::uint64_t{0}),
               c.value("driven", std::uint64_t{0}), c.value("mobile", std::uint64_t{0})};
  }

 private:
  static constexpr int kShear = kFirstScenePhase + 1, kDone = kFirstScenePhase + 2;

  // Fine blocks: one per pair of frames unless measure.blocks says otherwise.
  int fine_blocks(double duration) const {
    const long long given = config().integer("measure.blocks");
    return given > 0 ? static_cast<int>(given) : std::max(1, static_cast<int>(std::lround(duration / frame_every_)));
  }

  CouetteProfileSettings profile_settings(double t_shear) const {
    CouetteProfileSettings s;
    s.window = {t_shear + window_lo_, t_shear + window_hi_, fine_blocks(window_hi_ - window_lo_)};
    s.r_lo = r_in_;
    s.r_hi = r_out_;
    s.bin_width = config().number("measure.bin_width");
    s.measurement_slice = {config().number("measure.slice_lo"), config().number("measure.slice_hi")};
    s.height_slice_starts = config().numbers("measure.height_slices");
    s.inner_radius = r_in_;
    s.wall_angular_velocity = omega_;
    return s;
  }

  // The whole shear, one block per pair of frames, in the measurement slice only: b(t) in history blocks.
  CouetteProfileSettings history_settings(double t_shear) const {
    CouetteProfileSettings s = profile_settings(t_shear);
    s.window = {t_shear, t_shear + duration_, std::max(1, static_cast<int>(std::lround(duration_ / frame_every_)))};
    s.height_slice_starts.clear();
    return s;
  }

  void add_frame(PositionFrame frame) {
    history_->add_frame(frame);
    profiles_->add_frame(std::move(frame));
  }

  nlohmann::json write_history(const std::string& dir) const;

  // Groups are fixed once, by radius, at the start of shearing (docs/physics/dem.md §5.2, D6).
  void carve(Simulation& sim) {
    auto& p = sim.particles();
    auto radius = [&](std::size_t i) { return std::hypot(p.x[i].x(), p.x[i].y()); };
    const double core = r_in_ - band_, rim = r_out_ + frozen_;
    const std::size_t before = p.size();
    sim.remove_where([&](std::size_t i) { return radius(i) < core || radius(i) > rim; });
    carved_ = {};
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = radius(i);
      if (r < core || r > rim) continue;
      if (r > r_out_) {
        sim.set_group(i, Group::frozen);
        ++carved_.frozen;
      } else if (r < r_in_) {
        sim.set_group(i, Group::driven);
        ++carved_.driven;
      } else {
        ++carved_.mobile;
      }
    }
    carved_.removed = before - carved_.frozen - carved_.driven - carved_.mobile;
    spdlog::info("couette: carved the cell: {} mobile, {} driven, {} frozen, {} deleted", carved_.mobile, carved_.driven,
                 carved_.frozen, carved_.removed);
  }

  struct Carving {
    std::uint64_t removed = 0, frozen = 0, driven = 0, mobile = 0;
  };
  double container_, r_in_, r_out_, band_, frozen_, omega_, wedge_;
  double duration_, window_lo_, window_hi_, frame_every_, history_block_, fit_lo_, fit_hi_;
  bool generated_, core_excluded_;
  double fill_inner_ = 0.0;  // the fill reaches in to this radius
  std::size_t inner_wall_ = 0;
  std::optional<std::size_t> fill_wall_;
  double t_shear_ = 0.0, next_frame_ = 0.0;
  Carving carved_;
  std::unique_ptr<CouetteVelocityProfiles> profiles_;
  std::unique_ptr<CouetteVelocityProfiles> history_;
};

// b and the near-wall velocity in consecutive history blocks over the whole shear (half_width_history.csv),
// and where the transient ends by MSER on b (measure/transient.hpp).
nlohmann::json CouetteScenario::write_history(const std::string& dir) const {
  const int per_block = std::max(1, static_cast<int>(std::lround(history_block_ / frame_every_)));
  const int count = history_->blocks() / per_block;
  io::CsvTable table({"t_lo", "t_hi", "half_width", "half_width_uncertainty", "half_width_angular",
                      "half_width_angular_uncertainty", "near_wall_velocity", "near_wall_velocity_uncertainty", "pairs"});
  std::vector<double> b_series, v_series;
  for (int k = 0; k < count; ++k) {
    const BlockRange over{k * per_block, (k + 1) * per_block};
    const auto within = [&](int first, int last) {
      return history_->linear_profile(0, over, {over.first + first, over.first + last});
    };
    auto error_of = [&](const measure::ProfileQuantity& q) { return measure::profile_quantity_error(per_block, within, q); };
    const auto b = error_of([&](const sfr::Profile& p) { return half_width_or_nan(p, fit_lo_, fit_hi_, sfr::FitQuantity::linear); });
    const auto ba = error_of([&](const sfr::Profile& p) { return half_width_or_nan(p, fit_lo_, fit_hi_, sfr::FitQuantity::angular); });
    const auto v = error_of([&](const sfr::Profile& p) { return near_wall_velocity(p, r_in_); });
    std::uint64_t pairs = 0;
    for (int f = over.first; f < over.last; ++f) pairs += history_->bins().pairs(f);
    table.add_row({k * history_block_, (k + 1) * history_block_, b.value, b.standard_error, ba.value, ba.standard_error,
                   v.value, v.standard_error, static_cast<double>(pairs)});
    b_series.push_back(b.value);
    v_series.push_back(v.value);
  }
  table.write((fs::path(dir) / "half_width_history.csv").string());
  const auto transient_of = [&](const std::vector<double>& series) {
    nlohmann::json t;
    try {
      const measure::TransientCut cut = measure::detect_transient(series);
      t = {{"settled_after", cut.first_kept * history_block_},
           {"settled_mean", cut.mean},
           {"settled_mean_uncertainty", cut.standard_error},
           {"trend_per_block", cut.trend},
           {"trend_per_block_uncertainty", cut.trend_error},
           {"settled", cut.settled},
           {"window_starts_after_transient", window_lo_ + 1e-9 >= cut.first_kept * history_block_}};
    } catch (const std::invalid_argument& e) {
      t = {{"settled_after", nullptr}, {"note", e.what()}};
    }
    return t;
  };
  // b's transient at the top; the near-wall velocity's (the slow migration away from the band) beside it.
  nlohmann::json out = transient_of(b_series);
  out["block"] = history_block_;
  out["blocks"] = count;
  out["near_wall_velocity"] = transient_of(v_series);
  return out;
}

void CouetteScenario::write_results(const std::string& dir, nlohmann::json& results) {
  if (config().text("measure.from") == "snapshots") {
    profiles_ = std::make_unique<CouetteVelocityProfiles>(profile_settings(t_shear_));
    history_ = std::make_unique<CouetteVelocityProfiles>(history_settings(t_shear_));
    for_each_frame([&](PositionFrame f) { add_frame(std::move(f)); });
  }
  io::CsvTable table({"slice_lo", "slice_hi", "r", "omega_over_omega_w", "omega_uncertainty", "v_over_v_w",
                      "v_uncertainty", "samples"});
  for (std::size_t k = 0; k < profiles_->slice_count(); ++k) {
    const sfr::Profile w = profiles_->angular_profile(k), v = profiles_->linear_profile(k);
    for (std::size_t b = 0; b < w.size(); ++b)
      table.add_row({profiles_->slice(k).lo, profiles_->slice(k).hi, w.position[b], w.value[b],
                     w.uncertainty.empty() ? NAN : w.uncertainty[b], v.value[b],
                     v.uncertainty.empty() ? NAN : v.uncertainty[b], w.samples[b]});
  }
  table.write((fs::path(dir) / "profiles.csv").string());

  const CouetteMeasurement measured{r_in_, r_out_, fit_lo_, fit_hi_, profiles_->linear_profile(0), profiles_->blocks(),
                                    [&](int first, int last) {
                                      return profiles_->linear_profile(0, {0, profiles_->blocks()}, {first, last});
                                    }};
  const nlohmann::json comparison = compare_couette(config(), measured, dir);
  results["couette"] = {{"shear_started_at", t_shear_},
                        {"mobile", carved_.mobile},
                        {"driven", carved_.driven},
                        {"frozen", carved_.frozen},
                        {"deleted_at_carving", carved_.removed},
                        {"wedge_angle_degrees", wedge_ * 180.0 / M_PI},
                        {"fit_window", {fit_lo_, fit_hi_}},
                        {"half_width", comparison["dem"]["half_width"]},
                        {"near_wall_velocity", comparison["dem"]["near_wall_velocity"]},
                        {"transient", write_history(dir)},
                        {"pairs_used", profiles_->statistics().pairs_used}};
  io::write_atomically((fs::path(dir) / "comparison.json").string(), [&](std::ostream& o) {
    o << nlohmann::json{{"scene", "couette"}, {"inputs", config().json()}, {"comparison", comparison},
                        {"dem", results["couette"]}}
             .dump(2)
      << "\n";
  });
  results["comparison"] = comparison;
  write_run_report(dir, "couette", kCouettePlotScript, comparison,
                   [&](std::ostream& md, bool plotted) { couette_run_findings(md, comparison, plotted); });
  const auto& transient = results["couette"]["transient"];
  // The error is null where the window holds too few blocks to leave any out.
  const double b_error = io::number_at(comparison, "/half_width_dem_uncertainty");
  spdlog::info("couette: half-width b = {:.3f} {} d (DEM, {} velocity, {} < r < {}{}); SFR {:.3f} d ({})",
               comparison["half_width_dem"].get<double>(),
               std::isfinite(b_error) ? fmt::format("+- {:.3f}", b_error) : std::string("(error unknown)"),
               config().text("sfr.fit_quantity"), fit_lo_, fit_hi_,
               !std::isfinite(b_error) ? "; the window is too short to measure an error"
               : comparison["half_width_dem_uncertainty_plateau"] == true ? "" : "; the error is a lower bound",
               comparison["half_width_sfr"].get<double>(), config().text("sfr.wall"));
  if (transient.contains("settled_after") && !transient["settled_after"].is_null())
    spdlog::info("couette: b(t) in {:.0f} tau blocks settles after {:.0f} tau of shear (MSER){}; the window starts at {:.0f} tau",
                 history_block_, transient["settled_after"].get<double>(),
                 transient["settled"].get<bool>() ? "" : ", and still drifts after it", window_lo_);
  if (!transient["near_wall_velocity"].value("settled", true))
    spdlog::warn("couette: the near-wall velocity still drifts at the end of the shear ({:+.4f} +- {:.4f} per {:.0f} tau): "
                 "the slow shift the thesis ascribes to migration away from the rotating wall may not have saturated",
                 transient["near_wall_velocity"]["trend_per_block"].get<double>(),
                 transient["near_wall_velocity"]["trend_per_block_uncertainty"].get<double>(), history_block_);
}

const ScenarioRegistration registration{{
    "couette",
    "the thesis's annular Couette cell: pack, carve driven band, gap and frozen layer, shear, measure omega(r)",
    couette_schema,
    [](const io::Config& config) { return std::make_unique<CouetteScenario>(config); },
    [](const io::Config& c) {
      const CouetteScenario scene(c);
      const double n = static_cast<double>(scene.particle_count()), dt = c.number("time.dt");
      const double shear = c.is_null("shear.duration") ? 11.0 / c.number("shear.angular_velocity") : c.number("shear.duration");
      // After the carving only r_in - band < r < r_out + frozen is left.
      const FillRegion filled = scene.fill_region();
      const double kept_share = std::min(1.0, (std::pow(scene.rim(), 2) - std::pow(scene.core(), 2)) /
                                                  (filled.r_hi * filled.r_hi - filled.r_lo * filled.r_lo));
      const double fill = c.text("packing.method") == "pour" ? 0.5 * n / scene.pour_rate() : 0.0;
      return ((packing_tau(c, n, filled.base_area()) - fill) + 0.5 * fill + kept_share * shear) * n / dt;
    },
    {"shear.", "measure.", "sfr.", "output."},
    {"geometry.fill_inner_radius"},
    couette_reporting(),
}};

}  // namespace
}  // namespace sfrdem::scenarios
