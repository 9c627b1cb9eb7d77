#include "scenarios/chapter_scene.hpp"

#include "measure/profile_serialization.hpp"
#include "io/atomic_file.hpp"
#include "io/checksum.hpp"
#include "io/config.hpp"
#include "io/lammps_files.hpp"
#include "io/snapshot_file.hpp"
#include "scenarios/packing/loose_fill.hpp"
#include "scenarios/run/interrupt.hpp"
#include "scenarios/run/run_cost.hpp"
#include "scenarios/scene_builder.hpp"
#include "scenarios/state_fields.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace sfrdem::scenarios {

namespace fs = std::filesystem;

ChapterScene::ChapterScene(io::Config config, std::string name) : config_(std::move(config)), name_(std::move(name)) {
  check_time_step(config_);
}

void ChapterScene::record_thermo(const Simulation& s) {
  const double n = std::max<double>(1.0, static_cast<double>(s.particles().size()));
  thermo_.add_row({s.time(), static_cast<double>(s.particles().size()), s.last_health().kinetic_energy / n,
                   static_cast<double>(s.statistics().touching_pairs), s.last_health().max_overlap_fraction,
                   static_cast<double>(s.removed_count()), static_cast<double>(s.statistics().rebuilds)});
}

void ChapterScene::after_step(const Simulation& s) {
  if (s.time() >= next_thermo_ - 0.5 * s.dt()) {
    record_thermo(s);
    next_thermo_ += config_.number("output.thermo_every");
  }
  outputs_->write_due(s);
}

std::uint64_t ChapterScene::quiet_steps(const Simulation& s) const {
  return std::min(SceneRun::steps_clear_of(s, next_thermo_), SceneRun::steps_clear_of(s, outputs_->next_due()));
}

void ChapterScene::for_each_frame(const std::function<void(PositionFrame)>& use) const {
  std::vector<std::string> files;
  if (fs::is_directory(frames_)) {
    for (const auto& entry : fs::directory_iterator(frames_))
      if (entry.is_regular_file()) files.push_back(entry.path().string());
  } else if (fs::is_regular_file(frames_)) {
    files.push_back(frames_);
  }
  std::vector<std::string> snapshots;
  for (const auto& f : files)
    if (fs::path(f).extension() == ".bin") snapshots.push_back(f);
  if (!snapshots.empty()) {
    std::sort(snapshots.begin(), snapshots.end());  // zero-padded step numbers sort in time order
    for (const auto& f : snapshots) use(io::read_snapshot(f).positions);
    return;
  }
  // LAMMPS dumps: files in the order of their first timestep, each read whole only when its turn comes.
  std::vector<std::pair<long long, std::string>> dumps;
  for (const auto& f : files) dumps.emplace_back(io::read_lammps_dump_tables(f, 1).front().timestep, f);
  std::sort(dumps.begin(), dumps.end());
  const double dt = config_.number("time.dt");
  for (const auto& [first, f] : dumps)
    for (const auto& table : io::read_lammps_dump_tables(f)) {
      PositionFrame frame = io::position_frame_of(table, dt, f);
      frame.images.wedge_angle = wedge_angle();
      use(std::move(frame));
    }
}

void ChapterScene::measure_again(const std::string& run_dir, nlohmann::json results, io::Manifest& manifest) {
  const nlohmann::json& packing = results.value("packing", nlohmann::json::object());
  packing_stats_.particles = packing.value("particles", std::uint64_t{0});
  packing_stats_.bed_height = packing.value("bed_height", 0.0);
  packing_stats_.bulk_fraction = packing.value("bulk_fraction", 0.0);
  packing_stats_.mean_fraction = packing.value("mean_fraction", 0.0);
  settled_time_ = packing.value("settled_at", 0.0);
  restore_for_remeasure(run_dir, results);
  write_results(output_dir_, results);
  manifest.data()["results"] = results;
  manifest.write();
}

void ChapterScene::remeasure(const std::string& run_dir, const nlohmann::json& run_manifest, const RunOptions& options,
                             io::Manifest& manifest) {
  output_dir_ = options.output_dir;
  frames_ = (fs::path(run_dir) / "snapshots").string();
  if (!fs::is_directory(frames_) || fs::is_empty(frames_))
    throw std::runtime_error(run_dir + " holds no snapshots to measure (the run needs measure.write_snapshots)");
  nlohmann::json results = run_manifest.value("results", nlohmann::json::object());
  results["remeasured_from"] = run_dir;
  measure_again(run_dir, results, manifest);
}

void ChapterScene::measure_frames(const std::string& frames, double start, const RunOptions& options,
                                  io::Manifest& manifest) {
  output_dir_ = options.output_dir;
  frames_ = frames;
  // The scene's own results block, as far as frames can say: when its shear or drain began.
  const nlohmann::json results = {{"measured_frames", frames},
                                  {name_, {{"shear_started_at", start}, {"orifice_opened_at", start}}}};
  measure_again("", results, manifest);
}

namespace {
// A packing this program wrote (NAME.dump with NAME.json beside it) must have the size and CRC-32 its
// NAME.json records; a dump from elsewhere is checked only by being read.
void check_recorded_checksum(const io::Config& config, const std::string& dump) {
  const fs::path record = fs::path(dump).replace_extension(".json");
  if (fs::path(dump).extension() == ".json")  // the record named instead of its dump
    config.error("packing.file", dump + " is a packing's record; name its dump, " +
                                     fs::path(dump).replace_extension(".dump").string());
  if (!fs::exists(record)) return;
  nlohmann::json info;
  try {
    info = io::read_json_file(record.string());
  } catch (const std::exception& e) {
    config.error("packing.file", std::string("its record ") + record.string() + " cannot be read: " + e.what());
  }
  if (!info.contains("dump_crc32") || !info.contains("dump_bytes")) return;
  std::ifstream in(dump, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.size() != info["dump_bytes"].get<std::size_t>() ||
      io::crc32_of(bytes.data(), bytes.size()) != info["dump_crc32"].get<std::uint32_t>())
    config.error("packing.file", dump + " is damaged: its size or CRC-32 differs from what " + record.string() +
                                     " records (" + std::to_string(bytes.size()) + " bytes, " +
                                     info["dump_bytes"].dump() + " recorded)");
}
}  // namespace

io::LammpsParticles ChapterScene::read_packing_file() const {
  if (config_.text("packing.file").empty()) config_.error("packing.file", "is required when packing.method is file");
  const std::string file = path_relative_to(config_.file(), config_.text("packing.file"));
  check_recorded_checksum(config_, file);
  try {
    return io::read_lammps_dump(file);
  } catch (const std::runtime_error& e) {
    config_.error("packing.file", e.what());
  }
}

void ChapterScene::check_input_files() const {
  if (config_.text("packing.method") == "file") read_packing_file();
}

void ChapterScene::run(const RunOptions& options, io::Manifest& manifest) {
  output_dir_ = options.output_dir;
  frames_ = (fs::path(output_dir_) / "snapshots").string();
  auto simulation = make_simulation(config_, options.threads);
  Simulation& sim = *simulation;
  build(sim);
  const auto [box_lo, box_hi] = dump_box();
  outputs_ = std::make_unique<ParticleOutputs>(
      output_dir_, ParticleOutputSettings{config_.number("output.dump_every"), config_.number("output.vtk_every"), 0.0, 0.0,
                                          config_.boolean("output.compress")},
      box_lo, box_hi);
  InterruptGuard guard;
  SceneRun run(sim, output_dir_, config_.json(), config_.number("output.checkpoint_every"),
               [this](std::ostream& out) { save_state(out); },
               options.stop_at);
  run.after_each_checkpoint(progress_recorder(sim, manifest, name_));
  if (options.resume) {
    SceneRun::restore(output_dir_, sim, [this](std::istream& in) { load_state(in); }, config_.json());
    spdlog::info("{}: resumed at t = {:.3f} tau (phase {})", name_, sim.time(), phase_);
  } else {
    const std::string method = config_.text("packing.method");
    if (method == "generate") {
      LooseFillSettings fill;
      fill.region = fill_region();
      fill.count = particle_count();
      fill.packing_fraction = config_.number("packing.generate.fraction");
      fill.diameter = config_.number("particles.diameter");
      fill.density = config_.number("particles.density");
      fill.seed = static_cast<std::uint64_t>(config_.integer("seed"));
      for (const ParticleState& p : loose_fill(fill)) sim.particles().add(p);
      phase_ = kSettle;
    } else if (method == "file") {
      for (const ParticleState& p : read_packing_file().particles) sim.particles().add(p);
      phase_ = kSettle;
    }
    try {
      sim.initialise();
    } catch (const std::invalid_argument& e) {
      config_.error("", e.what());
    }
  }
  thermo_.open((fs::path(output_dir_) / "thermo.csv").string());
  make_packing(sim, run);
  run_scene_phases(sim, run);
  // The closing row, once: a run resumed from its final checkpoint (killed while it wrote its
  // results) holds it already.
  if (const auto times = thermo_.table().column("time"); times.empty() || times.back() != sim.time()) record_thermo(sim);
  run.checkpoint();

  nlohmann::json& results = manifest.data()["results"];
  results["particles"] = sim.particles().size();
  results["removed"] = sim.removed_count();
  results["simulated_tau"] = sim.time();
  results["packing"] = {{"particles", packing_stats_.particles}, {"bed_height", packing_stats_.bed_height},
                        {"bulk_fraction", packing_stats_.bulk_fraction}, {"mean_fraction", packing_stats_.mean_fraction},
                        {"settled_at", settled_time_}};
  results["cost"] = run_cost(sim, options.threads);
  write_results(output_dir_, results);
  manifest.write();
}

void ChapterScene::make_packing(Simulation& sim, SceneRun& run) {
  const std::string method = config_.text("packing.method");
  if (phase_ == kFill) {
    if (!pourer_) {
      pourer_ = std::make_unique<Pourer>(pour_settings(), sim.time());
      spdlog::info("{}: pouring {} particles at {:.4g}/tau; the last is due at t = {:.1f} tau", name_, particle_count(),
                   pour_rate(), pourer_->scheduled_end());
    }
    run.advance(
        "pour", INFINITY,
        [&] {
          pourer_->insert_due(sim);
          after_step(sim);
        },
        [&] { return pourer_->done(); });
    settle_until_ = sim.time() + config_.number("packing.settle_time");
    phase_ = kSettle;
  }
  if (phase_ == kSettle) {
    if (method == "pour") {
      run.advance("settle", settle_until_, [&] { after_step(sim); }, {}, [&] { return quiet_steps(sim); });
    } else {
      // Let the loose fill fall freely for twice the free-fall time from its top, then apply a
      // viscous drag until it is quiet. The drag is needed: with the default Hertz law and no
      // tangential damping, sticking contacts keep a packing trembling at KE/N ~ 1e-5 indefinitely
      // (the Hertz factor makes the tangential spring non-conservative), exactly as in LAMMPS.
      double top = 0.0;
      for (const Vec3& x : sim.particles().x) top = std::max(top, x.z());
      const double g = std::max(sim.settings().gravity.norm(), 1e-12);
      // A packing read from a file is already down.
      if (settle_until_ == 0.0) settle_until_ = sim.time() + (method == "file" ? 0.0 : 2.0 * std::sqrt(2.0 * top / g));
      const double threshold = config_.number("packing.settle_ke");
      const double n = std::max<double>(1.0, static_cast<double>(sim.particles().size()));
      run.advance("fall", settle_until_, [&] { after_step(sim); }, {}, [&] { return quiet_steps(sim); });
      sim.set_viscous_damping(config_.number("packing.settle_drag"));
      run.advance("settle", settle_until_ + config_.number("packing.max_settle_time"), [&] { after_step(sim); },
                  [&] { return sim.last_health().kinetic_energy / n < threshold; });
      sim.set_viscous_damping(0.0);
      if (sim.last_health().kinetic_energy / n >= threshold)
        spdlog::warn("{}: the packing did not settle below {} m d^2/tau^2 per particle within packing.max_settle_time",
                     name_, threshold);
    }
    settled_time_ = sim.time();
    packing_stats_ = packing_stats(sim.particles(), fill_region().occupied_by(sim.particles()).base_area());
    spdlog::info("{}: packing settled at t = {:.2f} tau: {} particles, bed height {:.2f} d, bulk fraction {:.4f}",
                 name_, settled_time_, packing_stats_.particles, packing_stats_.bed_height, packing_stats_.bulk_fraction);
    if (config_.boolean("packing.save")) {
      const auto [lo, hi] = dump_box();
      const auto& b = sim.boundaries();
      std::ostringstream dump;
      io::write_lammps_dump(dump, {static_cast<long long>(sim.step_count()), lo, hi, {b.periodic(0), b.periodic(1), b.periodic(2)}},
                            sim.particles());
      const std::string text = std::move(dump).str();
      io::write_atomically((fs::path(output_dir_) / "packing.dump").string(), [&](std::ostream& o) { o << text; });
      // The dump stays a plain LAMMPS dump (OVITO and LAMMPS read it); its size and CRC-32 are kept
      // beside it, so that a case reading it later finds a damaged one.
      const nlohmann::json info = {{"scenario", name_},
                                   {"dump_bytes", text.size()},
                                   {"dump_crc32", io::crc32_of(text.data(), text.size())},
                                   {"method", method},
                                   {"particles", packing_stats_.particles},
                                   {"bed_height", packing_stats_.bed_height},
                                   {"bulk_fraction", packing_stats_.bulk_fraction},
                                   {"mean_fraction", packing_stats_.mean_fraction},
                                   {"kinetic_energy_per_particle", packing_stats_.kinetic_energy_per_particle},
                                   {"time", settled_time_},
                                   {"contact", config_.json()["contact"]}};
      io::write_atomically((fs::path(output_dir_) / "packing.json").string(),
                           [&](std::ostream& o) { o << info.dump(2) << "\n"; });
    }
    on_packing_settled(sim);
    phase_ = kFirstScenePhase;
    run.checkpoint();
  }
}

PourSettings ChapterScene::pour_settings() const {
  PourSettings pour;
  pour.region = fill_region();
  pour.region.z_lo = config_.number("packing.pour.z_lo");
  pour.region.z_hi = config_.number("packing.pour.z_hi");
  pour.rate = pour_rate();
  pour.interval = config_.number("packing.pour.interval");
  pour.count = particle_count();
  pour.diameter = config_.number("particles.diameter");
  pour.density = config_.number("particles.density");
  pour.seed = static_cast<std::uint64_t>(config_.integer("seed"));
  return pour;
}

template <class Fields, class Self>
void ChapterScene::state_fields(Fields& f, Self& s) {
  f.u64(s.phase_);
  f.optional(s.pourer_, s.phase_ == kFill, [&] { return std::make_unique<Pourer>(s.pour_settings(), 0.0); });
  f.f64(s.settle_until_);
  f.f64(s.settled_time_);
  f.u64(s.packing_stats_.particles);
  f.f64(s.packing_stats_.bed_height);
  f.f64(s.packing_stats_.bulk_fraction);
  f.f64(s.packing_stats_.mean_fraction);
  f.f64(s.packing_stats_.kinetic_energy_per_particle);
  f.f64(s.next_thermo_);
  f.object(s.thermo_.table());
  f.object(*s.outputs_);
}

void ChapterScene::save_state(std::ostream& out) const {
  SceneFieldsOut fields{out};
  state_fields(fields, *this);
  save_scene_state(out);
}

void ChapterScene::load_state(std::istream& in) {
  SceneFieldsIn fields(in, "checkpoint");
  state_fields(fields, *this);
  load_scene_state(in);
}

}  // namespace sfrdem::scenarios
