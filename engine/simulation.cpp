#include "engine/simulation.hpp"

#include "engine/cpu_path_dispatch.hpp"
#include "engine/motion_kernels.hpp"
#include "engine/pair_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <time.h>

namespace sfrdem {

namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

FirstHalf first_half_of(const SimulationSettings& s) {
  return {s.dt, 0.5 * s.dt, 0.5 * s.dt / kSphereInertiaFactor, s.integrator == Integrator::velocity_verlet};
}

// The first half of a step for lane type T at slot i, with its tallies.
template <class T>
[[gnu::always_inline]] inline void begin_step(const MotionArrays& arrays, std::uint32_t i, MotionLanes<T>& p,
                                              const FirstHalf& half, LaneMaxima<T>& m) {
  T x_built[3];
  load_vectors(arrays.x_built + 3 * std::size_t{i}, x_built);
  m.displacement = lane_max(m.displacement, begin_lanes(p, x_built, half));
  m.driven |= p.group == kWideDriven;
}

}  // namespace

Integrator parse_integrator(const std::string& name) {
  if (name == "velocity_verlet") return Integrator::velocity_verlet;
  if (name == "symplectic_euler") return Integrator::symplectic_euler;
  throw std::invalid_argument("unknown integrator '" + name + "' (velocity_verlet or symplectic_euler)");
}

const char* integrator_name(Integrator integrator) {
  return integrator == Integrator::velocity_verlet ? "velocity_verlet" : "symplectic_euler";
}

Simulation::Simulation(SimulationSettings settings)
    : settings_(std::move(settings)),
      parallel_(std::make_unique<Parallel>(settings_.threads, settings_.runtime)),
      monitor_(settings_.health) {
  if (!(settings_.dt > 0.0) || !std::isfinite(settings_.dt)) throw std::invalid_argument("dt must be positive");
  if (!(settings_.neighbor.skin >= 0.0)) throw std::invalid_argument("neighbour skin must be non-negative");
  settings_.cpu_path = resolve_cpu_path(settings_.cpu_path);
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::add_wall(Wall wall) {
  if (initialised_) throw std::logic_error("walls must be added before initialise()");
  validate_wall(wall);
  if (wall_slots_ + wall.slots() > 32) throw std::invalid_argument("at most 32 wall history slots");
  wall.first_slot = wall_slots_;
  wall_slots_ += wall.slots();
  walls_.push_back(std::move(wall));
}

Wall& Simulation::wall(std::size_t k) {
  if (initialised_) throw std::logic_error("walls change after initialise() only through set_wall_enabled or set_hole_open");
  return walls_.at(k);
}

void Simulation::set_wall_enabled(std::size_t k, bool enabled) { walls_.at(k).enabled = enabled; }

void Simulation::set_hole_open(std::size_t k, bool open) {
  PlaneWall* plane = std::get_if<PlaneWall>(&walls_.at(k).shape);
  if (!plane) throw std::invalid_argument("wall '" + walls_[k].name + "' is not a plane and has no hole");
  plane->hole_open = open;  // the hole lies in the plane: the wall's candidates stay the same
}

void Simulation::set_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be positive");
  settings_.dt = dt;
}

void Simulation::set_pair_friction(double mu) {
  if (!(mu >= 0.0)) throw std::invalid_argument("friction must be non-negative");
  settings_.pair.mu = mu;
}

void Simulation::set_viscous_damping(double rate) {
  if (!(rate >= 0.0)) throw std::invalid_argument("viscous damping must be non-negative");
  settings_.viscous_damping = rate;
}

void Simulation::insert(const ParticleState& p) {
  ParticleState q = p;
  if (q.id == 0) q.id = next_id_;
  next_id_ = std::max(next_id_, q.id + 1);
  pending_insertions_.push_back(q);
  rebuild_needed_ = true;
}

void Simulation::remove_where(const std::function<bool(std::size_t)>& predicate) {
  pending_removal_.resize(particles_.size(), 0);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!pending_removal_[i] && predicate(i)) {
      pending_removal_[i] = 1;
      removals_pending_ = true;
      rebuild_needed_ = true;
    }
}

void Simulation::set_group(std::size_t slot, Group g) {
  particles_.group[slot] = g;
  if (g != Group::mobile) {
    particles_.v[slot].setZero();
    particles_.omega[slot].setZero();
  }
  // A driven particle moves from where and when it joined the group (before initialise(), from
  // where it starts at t = 0, which initialise() records).
  if (slot < driven_origin_.size()) {
    driven_origin_[slot] = particles_.x[slot];
    driven_start_[slot] = time_;
  }
  rebuild_needed_ = true;  // the excluded pairs change
}

TimeStepContext Simulation::time_step_context() const {
  double radius = 0.5, mass = 1.0;
  if (!particles_.empty()) {
    radius = 0.0;
    mass = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      radius += particles_.radius[i];
      mass += particles_.mass[i];
    }
    radius /= static_cast<double>(particles_.size());
    mass /= static_cast<double>(particles_.size());
  }
  const CollisionScales scales = collision_scales(settings_.law, settings_.pair, 0.5 * mass, 0.5 * radius,
                                                  settings_.reference_impact_speed);
  return {settings_.dt, settings_.law, scales, settings_.reference_impact_speed};
}

double Simulation::kinetic_energy() const {
  double ke = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.group[i] != Group::mobile) continue;
    const double m = particles_.mass[i], r = particles_.radius[i];
    ke += 0.5 * m * particles_.v[i].squaredNorm() +
          0.5 * kSphereInertiaFactor * m * r * r * particles_.omega[i].squaredNorm();
  }
  return ke;
}

std::size_t Simulation::bytes_per_particle() const {
  const std::size_t n = std::max<std::size_t>(particles_.size(), 1);
  const std::size_t bytes = ParticleStore::bytes_per_particle() * particles_.size() + list_.bytes() +
                            wall_shear_.capacity() * sizeof(Vec3) + x_at_build_.capacity() * sizeof(Vec3) +
                            wall_touching_.capacity() * sizeof(std::uint32_t) +
                            driven_origin_.capacity() * sizeof(Vec3) + driven_start_.capacity() * sizeof(double);
  return bytes / n;
}

void Simulation::initialise() {
  if (initialised_) return;
  if (particles_.size() > NeighborList::kMaxParticles) throw std::invalid_argument("too many particles");
  next_id_ = std::max(next_id_, particles_.max_id() + 1);
  wall_shear_.assign(particles_.size() * wall_slots_, Vec3::Zero());
  wall_touching_.assign(particles_.size(), 0u);
  driven_origin_ = particles_.x;
  driven_start_.assign(particles_.size(), 0.0);
  x_at_build_ = particles_.x;
  list_ = NeighborList{};
  list_.offset.assign(particles_.size() + 1, 0);
  for (auto& f : particles_.f) f.setZero();
  for (auto& t : particles_.torque) t.setZero();
  rebuild();
  dispatch_forces(/*update_history=*/false, /*integrate=*/false);
  reduce_health();
  monitor_.reset();
  initialised_ = true;
}

void Simulation::rebuild_neighbours() {
  if (!initialised_) initialise();
  rebuild();
}

void Simulation::evaluate_forces() {
  if (!initialised_) initialise();
  for (auto& f : particles_.f) f.setZero();
  for (auto& t : particles_.torque) t.setZero();
  dispatch_forces(/*update_history=*/false, /*integrate=*/false);
  reduce_health();
}

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) advance(/*begin_next=*/k + 1 < steps);
}

void Simulation::step() { advance(/*begin_next=*/false); }

void Simulation::advance(bool begin_next) {
  if (!initialised_) initialise();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  if (!next_begun_) initial_integrate();
  next_begun_ = false;
  // The clock moves to the end of the step with the positions, so that walls stand where they are at
  // that time during the force pass (as LAMMPS, which advances the step counter first).
  time_ += settings_.dt;
  ++step_;
  const auto t_integrated = std::chrono::steady_clock::now();
  stats_.integrate_seconds += std::chrono::duration<double>(t_integrated - t0).count();
  double max_disp = 0.0;
  for (const auto& t : tallies_) max_disp = std::max(max_disp, t.max_displacement_squared);
  const double half_skin = 0.5 * settings_.neighbor.skin;
  if (rebuild_needed_ || max_disp > half_skin * half_skin || largest_wall_shift() > half_skin) rebuild();
  const auto t_forces = std::chrono::steady_clock::now();
  dispatch_forces(/*update_history=*/true, /*integrate=*/true, begin_next);
  next_begun_ = begin_next;
  stats_.force_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_forces).count();
  reduce_health();
  const auto t1 = std::chrono::steady_clock::now();
  ++stats_.steps;
  stats_.particle_steps += particles_.size();
  stats_.wall_seconds += std::chrono::duration<double>(t1 - t0).count();
  stats_.cpu_seconds += process_cpu_seconds() - cpu0;
  monitor_.check(health_, step_, time_, particles_.size(), [this] { return time_step_context(); });
}

void Simulation::initial_integrate() {
  tallies_.assign(layout_.count, BlockTally{});
  parallel_->for_each(layout_.count, [&](std::size_t b) {
    on_cpu_path(settings_.cpu_path, [&] { drift_block(static_cast<int>(b)); });
  });
}

void Simulation::drift_block(int b) {
  const MotionArrays arrays(particles_, x_at_build_);
  const FirstHalf half = first_half_of(settings_);
  BlockMaxima maxima;
  over_lanes(vectors256_on(settings_.cpu_path), layout_.begin(b), layout_.end(b), [&](auto lane, std::uint32_t i) {
    using T = decltype(lane);
    MotionLanes<T> p;
    p.load(arrays, i);
    begin_step(arrays, i, p, half, maxima.of<T>());
    p.store(arrays, i);
  });
  double max_disp = maxima.displacement();
  if (maxima.driven()) max_disp = std::max(max_disp, place_driven(b));
  tallies_[b].max_displacement_squared = max_disp;
}

// Places block b's driven particles where their motion has them at the end of the step; returns
// their largest squared displacement since the last rebuild.
double Simulation::place_driven(int b) {
  const double dt = settings_.dt;
  const Vec3 axis = driven_.axis.normalized();
  const Vec3 spin = driven_.angular_velocity * axis;
  auto& p = particles_;
  double max_disp = 0.0;
  double turned_for = NAN;
  Mat3 turn = Mat3::Identity();
  for (std::uint32_t i = layout_.begin(b); i < layout_.end(b); ++i) {
    if (p.group[i] != Group::driven) continue;
    // From the particle's own start, by the whole angle turned since (as LAMMPS fix move does):
    // stepping the rotation would let rounding shrink the radius step after step.
    const double elapsed = time_ + dt - driven_start_[i];
    if (elapsed != turned_for) {  // particles that joined together share one rotation
      turned_for = elapsed;
      turn = Eigen::AngleAxisd(driven_.angular_velocity * elapsed, axis).toRotationMatrix();
    }
    const Vec3 arm = turn * (driven_origin_[i] - driven_.centre);
    p.x[i] = driven_.centre + arm + elapsed * driven_.velocity;
    p.v[i] = spin.cross(arm) + driven_.velocity;
    p.omega[i] = spin;
    max_disp = std::max(max_disp, (p.x[i] - x_at_build_[i]).squaredNorm());
  }
  return max_disp;
}

void Simulation::dispatch_forces(bool update_history, bool integrate, bool begin_next) {
  if (settings_.law == ContactLawKind::hooke) compute_forces<HookeHistoryLaw>(update_history, integrate, begin_next);
  else compute_forces<HertzHistoryLaw>(update_history, integrate, begin_next);
}

template <class Law>
void Simulation::compute_forces(bool update_history, bool integrate, bool begin_next) {
  const Law law{settings_.pair};
  tallies_.assign(layout_.count, BlockTally{});
  while (batches_.size() < static_cast<std::size_t>(layout_.count)) batches_.push_back(std::make_unique<PairBatch>());
  const std::function<void(int)> pairs = [&](int b) {
    on_cpu_path(settings_.cpu_path, [&] {
      if (update_history) compute_block_pairs<Law, true>(law, b);
      else compute_block_pairs<Law, false>(law, b);
    });
  };
  // A block is finished once both tasks that write its forces are done; nothing else reads its
  // particles in this pass (block_layout.hpp), so it may already begin the next step.
  const std::function<void(int)> finish = [&](int b) {
    on_cpu_path(settings_.cpu_path, [&] { finish_block(law, b, update_history, integrate, begin_next); });
  };
  parallel_->run_blocks(layout_, pairs, finish);
}

template <class Law, bool kUpdateHistory>
void Simulation::compute_block_pairs(const Law& law, int b) {
  const PairArrays a(particles_, list_, boundaries_);
  const double dt = settings_.dt;
  BlockTally& tally = tallies_[b];
  OverlapRecord largest{tally.max_overlap_fraction};
  std::uint64_t touching_count = 0;
  PairBatch& batch = *batches_[b];
  batch.size = 0;
  const bool compress = avx512_on(settings_.cpu_path);
  auto flush = [&] {
    batch.compute<Law, kUpdateHistory>(law.c, dt);
    touching_count += static_cast<std::uint64_t>(batch.size);
    scatter_batch(batch, a, largest);
  };
  auto touch = [&](std::uint32_t e, std::uint32_t i, std::uint32_t j, int image, double dx, double dy, double dz) {
    queue_pair(batch, a, e, i, j, image, dx, dy, dz);
    if (batch.full()) flush();
  };
  auto separated = [&](std::uint32_t e) {
    a.touching[e] = 0;
    a.shear[e].setZero();
  };

  // The block's entries in chunks, as one flat list: most rows hold only a few entries, so a loop per
  // owner would spend its time starting and ending. One pass computes every gap (as if the partner
  // were seen directly), then the touching pairs and the few seen through an image are
  // visited in entry order, so that the summation order is fixed by the lists alone.
  constexpr std::uint32_t kChunk = 256;
  constexpr std::uint32_t kPrefetchAhead = 8;
  alignas(64) double gap[kChunk];
  std::uint32_t visit[kChunk + kSelectWidth];  // the vector selection stores a whole vector past the end
  const std::uint32_t entries_end = list_.offset[layout_.end(b)];
  for (std::uint32_t start = list_.offset[layout_.begin(b)]; start < entries_end; start += kChunk) {
    const std::uint32_t n = std::min(kChunk, entries_end - start);
    chunk_gaps(a.owner + start, a.partner + start, n, a.x, a.radius, gap);
    std::uint32_t ended[kChunk];
    std::uint32_t endings = 0;
    const std::uint32_t visits =
        compress ? select_visits_compress(gap, a.partner + start, a.touching + start, n, visit, ended, endings)
                 : select_visits(gap, a.partner + start, a.touching + start, n, visit, ended, endings);
    for (std::uint32_t h = 0; h < endings; ++h) separated(start + ended[h]);
    for (std::uint32_t h = 0; h < visits; ++h) {
      // The velocities, spins and history of a pair a few visits ahead are requested now: they are
      // scattered, and waiting for each in turn dominated this loop.
      if (h + kPrefetchAhead < visits) {
        const std::uint32_t ahead = start + visit[h + kPrefetchAhead];
        const std::uint32_t j_ahead = NeighborList::slot_of(a.partner[ahead]);
        __builtin_prefetch(&a.v[j_ahead]);
        __builtin_prefetch(&a.omega[j_ahead]);
        __builtin_prefetch(&a.v[a.owner[ahead]]);
        __builtin_prefetch(&a.omega[a.owner[ahead]]);
        __builtin_prefetch(&a.shear[ahead]);
      }
      const std::uint32_t e = start + visit[h];
      const std::uint32_t i = a.owner[e];
      const std::uint32_t j = NeighborList::slot_of(a.partner[e]);
      const int image = NeighborList::image_of(a.partner[e]);
      const double* xi = a.x + 3 * i;
      if (!image) {
        const double* xj = a.x + 3 * j;
        touch(e, i, j, 0, xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]);
        continue;
      }
      const Vec3 xj = a.transforms[image].apply(a.position(j));
      const double dx = xi[0] - xj.x(), dy = xi[1] - xj.y(), dz = xi[2] - xj.z();
      const double radsum = a.radius[i] + a.radius[j];
      if (dx * dx + dy * dy + dz * dz < radsum * radsum) touch(e, i, j, image, dx, dy, dz);
      else if (a.touching[e]) separated(e);
    }
  }
  flush();
  tally.max_overlap_fraction = largest.fraction;
  if (largest.found) {
    tally.overlap_i = largest.i;
    tally.overlap_j = largest.j;
    tally.overlap_wall = -1;
  }
  tally.touching += touching_count;
}

template <class Law>
void Simulation::finish_block(const Law& /*pair_law*/, int b, bool update_history, bool integrate, bool begin_next) {
  auto& p = particles_;
  BlockTally& tally = tallies_[b];
  const double dt = settings_.dt;

  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    const Law law{wall.coefficients};
    const Vec3 displacement = wall.motion.velocity * time_;
    const std::uint32_t wall_bits = wall.history_bits();
    const std::vector<std::uint32_t>& candidates = wall_candidates_[b * walls_.size() + w];
    std::visit(
        [&](const auto& shape) {
          for (const std::uint32_t i : candidates) {
            Vec3* history = &wall_shear_[static_cast<std::size_t>(i) * wall_slots_ + wall.first_slot];
            // One bit per history slot says which slots hold a history, so that a particle away from
            // the wall costs no read of its (zero) histories.
            std::uint32_t& bits = wall_touching_[i];
            WallContact contact;
            if (!wall.enabled || !shape.find_contact(p.x[i], p.radius[i], displacement, contact)) {
              forget_wall_history(i, wall_bits);
              continue;
            }
            const std::uint32_t bit = 1u << (wall.first_slot + contact.slot);
            if (bits & wall_bits & ~bit)
              for (int s = 0; s < shape.slots(); ++s)
                if (s != contact.slot) history[s].setZero();
            bits = (bits & ~wall_bits) | bit;
            const Vec3 point = p.x[i] - contact.geometry.del;
            const Vec3 v_wall = wall.motion.velocity_at(point);
            const ContactKinematics k{p.v[i] - v_wall, p.radius[i] * p.omega[i], p.mass[i]};
            const ContactForce c = evaluate_contact(law, contact.geometry, k, history[contact.slot], update_history, dt);
            p.f[i] += c.force;
            p.torque[i] -= p.radius[i] * c.torque_arm;
            ++tally.wall_contacts;
            const double fraction = contact.geometry.overlap / (2.0 * p.radius[i]);
            if (fraction > tally.max_overlap_fraction) {
              tally.max_overlap_fraction = fraction;
              tally.overlap_i = i;
              tally.overlap_wall = static_cast<int>(w);
            }
          }
        },
        wall.shape);
  }

  if (begin_next) end_and_begin_step<true>(b, integrate);
  else end_and_begin_step<false>(b, integrate);
}

template <bool kBeginNext>
void Simulation::end_and_begin_step(int b, bool integrate) {
  const MotionArrays arrays(particles_, x_at_build_);
  const bool verlet = settings_.integrator == Integrator::velocity_verlet;
  const double dt = settings_.dt, dtf = verlet ? 0.5 * dt : dt;
  const SecondHalf second{{settings_.gravity.x(), settings_.gravity.y(), settings_.gravity.z()},
                          dtf, dtf / kSphereInertiaFactor, settings_.viscous_damping, integrate};
  const FirstHalf first = first_half_of(settings_);
  // One loop over the block, four particles at a time: the second half of this step with the block's
  // health tallies, and with kBeginNext the first half of the next step (inside run()), while the
  // particles are in registers. Which particle is the fastest or the first non-finite one is looked
  // up only when it is reported (reduce_health).
  BlockMaxima maxima;
  const bool four = vectors256_on(settings_.cpu_path);
  // The kinetic energy is summed in a fixed pattern of lanes, so that no sum's order depends on the
  // CPU path.
  constexpr std::uint32_t kChunk = 64, kLanes = 8;
  double lane_energy[kLanes] = {};
  for (std::uint32_t start = layout_.begin(b); start < layout_.end(b); start += kChunk) {
    const std::uint32_t stop = std::min(start + kChunk, layout_.end(b));
    alignas(64) double energy[kChunk];
    over_lanes(four, start, stop, [&](auto lane, std::uint32_t i) {
      using T = decltype(lane);
      LaneMaxima<T>& m = maxima.of<T>();
      MotionLanes<T> p;
      p.load(arrays, i);
      const LaneTally<T> t = end_lanes(p, second);
      store_values(energy + (i - start), t.kinetic_energy);
      m.speed = lane_max(m.speed, t.speed_squared);
      m.non_finite |= t.non_finite;
      if constexpr (kBeginNext) begin_step(arrays, i, p, first, m);
      p.store(arrays, i);
    });
    for (std::uint32_t k = 0; k < stop - start; ++k) lane_energy[k % kLanes] += energy[k];
  }
  double ke = 0.0;
  for (const double e : lane_energy) ke += e;
  BlockTally& tally = tallies_[b];
  tally.kinetic_energy = ke;
  tally.max_speed_squared = maxima.speed();
  tally.non_finite = maxima.non_finite();
  if constexpr (kBeginNext) {
    double max_disp = maxima.displacement();
    if (maxima.driven()) max_disp = std::max(max_disp, place_driven(b));
    tally.max_displacement_squared = max_disp;
  }
}

void Simulation::reduce_health() {
  StepHealth h;
  std::uint64_t touching = 0, wall_contacts = 0;
  const BlockTally* worst = nullptr;
  int fastest_block = -1, non_finite_block = -1;
  for (int b = 0; b < static_cast<int>(tallies_.size()); ++b) {
    const BlockTally& t = tallies_[b];
    h.kinetic_energy += t.kinetic_energy;
    touching += t.touching;
    wall_contacts += t.wall_contacts;
    if (t.max_overlap_fraction > h.max_overlap_fraction) {
      h.max_overlap_fraction = t.max_overlap_fraction;
      worst = &t;
    }
    if (t.max_speed_squared > h.max_speed_squared) {
      h.max_speed_squared = t.max_speed_squared;
      fastest_block = b;
    }
    if (t.non_finite && !h.non_finite) {
      h.non_finite = true;
      non_finite_block = b;
    }
  }
  // Which particle it is, only when the monitor will report it: a search through one block.
  const auto& p = particles_;
  auto speed_squared = [&](std::uint32_t i) { return p.v[i].squaredNorm(); };
  const double speed_limit = monitor_.limits().max_speed;
  if (fastest_block >= 0 && h.max_speed_squared > speed_limit * speed_limit) {
    double fastest = -1.0;
    for (std::uint32_t i = layout_.begin(fastest_block); i < layout_.end(fastest_block); ++i)
      if (p.group[i] == Group::mobile && speed_squared(i) > fastest) {
        fastest = speed_squared(i);
        h.fastest_id = p.id[i];
      }
  }
  if (non_finite_block >= 0)
    for (std::uint32_t i = layout_.begin(non_finite_block); i < layout_.end(non_finite_block); ++i)
      if (p.group[i] == Group::mobile && !std::isfinite(p.x[i].sum() + speed_squared(i))) {
        h.non_finite_id = p.id[i];
        h.non_finite_position = p.x[i];
        break;
      }
  if (worst) {
    h.overlap_id_i = particles_.id[worst->overlap_i];
    h.overlap_position = particles_.x[worst->overlap_i];
    if (worst->overlap_wall >= 0) {
      h.overlap_wall = walls_[worst->overlap_wall].name;
    } else {
      h.overlap_id_j = particles_.id[worst->overlap_j];
    }
  }
  stats_.touching_pairs = touching;
  stats_.wall_contacts = wall_contacts;
  health_ = h;
}

}  // namespace sfrdem
