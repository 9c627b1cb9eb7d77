#include "engine/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sfrdem {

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
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::add_wall(Wall wall) {
  if (initialised_) throw std::logic_error("walls must be added before initialise()");
  validate_wall(wall);
  wall.first_slot = wall_slots_;
  wall_slots_ += wall.slots();
  walls_.push_back(std::move(wall));
}

void Simulation::set_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be positive");
  settings_.dt = dt;
}

void Simulation::set_pair_friction(double mu) {
  if (!(mu >= 0.0)) throw std::invalid_argument("friction must be non-negative");
  settings_.pair.mu = mu;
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
                            wall_shear_.capacity() * sizeof(Vec3) + x_at_build_.capacity() * sizeof(Vec3);
  return bytes / n;
}

void Simulation::initialise() {
  if (initialised_) return;
  if (particles_.size() > NeighborList::kMaxParticles) throw std::invalid_argument("too many particles");
  next_id_ = std::max(next_id_, particles_.max_id() + 1);
  wall_shear_.assign(particles_.size() * wall_slots_, Vec3::Zero());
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

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) step();
}

void Simulation::step() {
  if (!initialised_) initialise();
  const auto t0 = std::chrono::steady_clock::now();
  initial_integrate();
  double max_disp = 0.0;
  for (const auto& t : tallies_) max_disp = std::max(max_disp, t.max_displacement_squared);
  const double half_skin = 0.5 * settings_.neighbor.skin;
  if (rebuild_needed_ || max_disp > half_skin * half_skin) rebuild();
  dispatch_forces(/*update_history=*/true, /*integrate=*/true);
  time_ += settings_.dt;
  ++step_;
  reduce_health();
  const auto t1 = std::chrono::steady_clock::now();
  ++stats_.steps;
  stats_.particle_steps += particles_.size();
  stats_.wall_seconds += std::chrono::duration<double>(t1 - t0).count();
  monitor_.check(health_, step_, time_, particles_.size(), time_step_context());
}

void Simulation::initial_integrate() {
  const double dt = settings_.dt;
  const double dtf = 0.5 * dt;
  const bool verlet = settings_.integrator == Integrator::velocity_verlet;
  const double dtfrotate = dtf / kSphereInertiaFactor;
  // The driven group turns by omega * dt per step about its axis.
  const Vec3 axis = driven_.axis.normalized();
  const Mat3 turn = Eigen::AngleAxisd(driven_.angular_velocity * dt, axis).toRotationMatrix();
  const Vec3 spin = driven_.angular_velocity * axis;
  auto& p = particles_;
  tallies_.assign(layout_.count, BlockTally{});
  parallel_->for_each(layout_.count, [&](std::size_t b) {
    double max_disp = 0.0;
    for (std::uint32_t i = layout_.begin(b); i < layout_.end(b); ++i) {
      switch (p.group[i]) {
        case Group::mobile:
          if (verlet) {
            p.v[i] += (dtf * p.inv_mass[i]) * p.f[i];
            p.omega[i] += (dtfrotate / (p.radius[i] * p.radius[i] * p.mass[i])) * p.torque[i];
          }
          p.x[i] += dt * p.v[i];
          break;
        case Group::driven: {
          const Vec3 arm = turn * (p.x[i] - driven_.centre);
          p.x[i] = driven_.centre + arm + dt * driven_.velocity;
          p.v[i] = spin.cross(arm) + driven_.velocity;
          p.omega[i] = spin;
          break;
        }
        case Group::frozen:
          break;
      }
      p.f[i].setZero();
      p.torque[i].setZero();
      max_disp = std::max(max_disp, (p.x[i] - x_at_build_[i]).squaredNorm());
    }
    tallies_[b].max_displacement_squared = max_disp;
  });
}

void Simulation::dispatch_forces(bool update_history, bool integrate) {
  if (settings_.law == ContactLawKind::hooke) compute_forces<HookeHistoryLaw>(update_history, integrate);
  else compute_forces<HertzHistoryLaw>(update_history, integrate);
}

template <class Law>
void Simulation::compute_forces(bool update_history, bool integrate) {
  const Law law{settings_.pair};
  tallies_.assign(layout_.count, BlockTally{});
  const std::function<void(int)> pairs = [&](int b) {
    if (update_history) compute_block_pairs<Law, true>(law, b);
    else compute_block_pairs<Law, false>(law, b);
  };
  const std::function<void(int)> finish = [&](int b) { finish_block(law, b, update_history, integrate); };
  parallel_->run_blocks(layout_, pairs, finish);
}

template <class Law, bool kUpdateHistory>
void Simulation::compute_block_pairs(const Law& law, int b) {
  auto& p = particles_;
  auto& list = list_;
  const auto& transforms = boundaries_.transforms();
  const double dt = settings_.dt;
  BlockTally& tally = tallies_[b];
  std::uint64_t touching = 0;
  double max_fraction = tally.max_overlap_fraction;
  for (std::uint32_t i = layout_.begin(b); i < layout_.end(b); ++i) {
    const Vec3 xi = p.x[i];
    const Vec3 vi = p.v[i];
    const double ri = p.radius[i];
    const Vec3 spin_i = ri * p.omega[i];
    const double mi = p.mass[i];
    const bool frozen_i = p.group[i] == Group::frozen;
    Vec3 fi = Vec3::Zero();
    Vec3 ti = Vec3::Zero();
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      const std::uint32_t packed = list.partner[e];
      const std::uint32_t j = NeighborList::slot_of(packed);
      const int image = NeighborList::image_of(packed);
      const ImageTransform* t = image ? &transforms[image] : nullptr;
      const Vec3 xj = t ? t->apply(p.x[j]) : p.x[j];
      const Vec3 del = xi - xj;
      const double rsq = del.squaredNorm();
      const double rj = p.radius[j];
      const double radsum = ri + rj;
      if (rsq >= radsum * radsum) {
        if (list.touching[e]) {
          list.touching[e] = 0;
          list.shear[e].setZero();
        }
        continue;
      }
      list.touching[e] = 1;
      ++touching;
      const double mj = p.mass[j];
      double meff = mi * mj / (mi + mj);
      if (frozen_i) meff = mj;
      if (p.group[j] == Group::frozen) meff = mi;
      const Vec3 vj = t ? t->rotate(p.v[j]) : p.v[j];
      const Vec3 spin_j = rj * (t ? t->rotate(p.omega[j]) : p.omega[j]);
      const double r = std::sqrt(rsq);
      const ContactGeometry g{del, rsq, r, radsum - r, ri * rj / radsum};
      const ContactKinematics k{vi - vj, spin_i + spin_j, meff};
      const ContactForce c = evaluate_contact(law, g, k, list.shear[e], kUpdateHistory, dt);
      fi += c.force;
      ti -= ri * c.torque_arm;
      if (t) {
        p.f[j] -= t->unrotate(c.force);
        p.torque[j] -= rj * t->unrotate(c.torque_arm);
      } else {
        p.f[j] -= c.force;
        p.torque[j] -= rj * c.torque_arm;
      }
      const double fraction = (radsum - r) / (2.0 * std::min(ri, rj));
      if (fraction > max_fraction) {
        max_fraction = fraction;
        tally.overlap_i = i;
        tally.overlap_j = j;
        tally.overlap_wall = -1;
      }
    }
    p.f[i] += fi;
    p.torque[i] += ti;
  }
  tally.max_overlap_fraction = max_fraction;
  tally.touching += touching;
}

template <class Law>
void Simulation::finish_block(const Law& /*pair_law*/, int b, bool update_history, bool integrate) {
  auto& p = particles_;
  BlockTally& tally = tallies_[b];
  const std::uint32_t begin = layout_.begin(b), end = layout_.end(b);
  const double dt = settings_.dt;

  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    const Law law{wall.coefficients};
    const Vec3 displacement = wall.motion.velocity * time_;
    std::visit(
        [&](const auto& shape) {
          for (std::uint32_t i = begin; i < end; ++i) {
            Vec3* history = &wall_shear_[static_cast<std::size_t>(i) * wall_slots_ + wall.first_slot];
            WallContact contact;
            const bool acts = wall.acts_on(p.group[i]);
            if (!acts || !shape.find_contact(p.x[i], p.radius[i], displacement, contact)) {
              for (int s = 0; s < shape.slots(); ++s)
                if (history[s] != Vec3::Zero()) history[s].setZero();
              continue;
            }
            for (int s = 0; s < shape.slots(); ++s)
              if (s != contact.slot && history[s] != Vec3::Zero()) history[s].setZero();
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

  const Vec3 g = settings_.gravity;
  const double dtf = settings_.integrator == Integrator::velocity_verlet ? 0.5 * dt : dt;
  const double dtfrotate = dtf / kSphereInertiaFactor;
  double ke = 0.0, max_speed = 0.0;
  for (std::uint32_t i = begin; i < end; ++i) {
    if (p.group[i] == Group::frozen) {
      p.f[i].setZero();
      p.torque[i].setZero();
      continue;
    }
    p.f[i] += p.mass[i] * g;
    if (p.group[i] != Group::mobile) continue;
    if (integrate) {
      p.v[i] += (dtf * p.inv_mass[i]) * p.f[i];
      p.omega[i] += (dtfrotate / (p.radius[i] * p.radius[i] * p.mass[i])) * p.torque[i];
    }
    const double v2 = p.v[i].squaredNorm();
    const double r = p.radius[i];
    ke += 0.5 * p.mass[i] * v2 + 0.5 * kSphereInertiaFactor * p.mass[i] * r * r * p.omega[i].squaredNorm();
    if (v2 > max_speed) {
      max_speed = v2;
      tally.fastest = i;
    }
    if (!std::isfinite(p.x[i].sum() + v2) && !tally.non_finite) {
      tally.non_finite = true;
      tally.non_finite_slot = i;
    }
  }
  tally.kinetic_energy = ke;
  tally.max_speed_squared = max_speed;
}

void Simulation::reduce_health() {
  StepHealth h;
  std::uint64_t touching = 0, wall_contacts = 0;
  const BlockTally* worst = nullptr;
  for (const BlockTally& t : tallies_) {
    h.kinetic_energy += t.kinetic_energy;
    touching += t.touching;
    wall_contacts += t.wall_contacts;
    if (t.max_overlap_fraction > h.max_overlap_fraction) {
      h.max_overlap_fraction = t.max_overlap_fraction;
      worst = &t;
    }
    if (t.max_speed_squared > h.max_speed_squared) {
      h.max_speed_squared = t.max_speed_squared;
      h.fastest_id = particles_.id[t.fastest];
    }
    if (t.non_finite && !h.non_finite) {
      h.non_finite = true;
      h.non_finite_id = particles_.id[t.non_finite_slot];
      h.non_finite_position = particles_.x[t.non_finite_slot];
    }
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
