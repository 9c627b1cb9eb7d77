#include "scenarios/packing/pour.hpp"

#include "measure/profile_serialization.hpp"
#include "scenarios/packing/sphere_placer.hpp"

#include <cmath>
#include <istream>
#include <ostream>

namespace sfrdem::scenarios {

Pourer::Pourer(PourSettings settings, double t_start)
    : settings_(std::move(settings)), t_start_(t_start), random_(settings_.seed) {}

double Pourer::scheduled_end() const {
  const double events = std::ceil(static_cast<double>(settings_.count) / (settings_.rate * settings_.interval));
  return t_start_ + (events - 1.0) * settings_.interval;
}

void Pourer::insert_due(Simulation& simulation) {
  if (done()) return;
  const double t_event = t_start_ + static_cast<double>(event_) * settings_.interval;
  if (simulation.time() + 0.5 * simulation.dt() < t_event) return;
  ++event_;
  const auto due = std::min<std::uint64_t>(
      settings_.count,
      static_cast<std::uint64_t>(std::llround(settings_.rate * static_cast<double>(event_) * settings_.interval)));
  if (due <= inserted_) return;
  // Everything already near the insertion region must be avoided.
  const double d = settings_.diameter;
  SpherePlacer placer(d);
  if (settings_.region.periodic_y)
    placer.set_periodic_y(settings_.region.y_lo, settings_.region.y_hi - settings_.region.y_lo);
  const auto& p = simulation.particles();
  FillRegion near = settings_.region;
  near.z_lo -= d;
  near.z_hi += d;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i].z() > near.z_lo && p.x[i].z() < near.z_hi) placer.add(p.x[i]);
  const double mass = settings_.density * M_PI / 6.0 * d * d * d;
  for (std::uint64_t n = inserted_; n < due; ++n) {
    bool placed = false;
    for (int attempt = 0; attempt < settings_.attempts && !placed; ++attempt) {
      const Vec3 x = settings_.region.random_point(random_, 0.5 * d);
      if (!placer.free_at(x)) continue;
      placer.add(x);
      ParticleState q;
      q.x = x;
      q.radius = 0.5 * d;
      q.mass = mass;
      simulation.insert(q);
      ++inserted_;
      placed = true;
    }
    if (!placed) {
      deferred_ += due - n;  // the region is crowded: the rest waits for the next event
      break;
    }
  }
}

void Pourer::save(std::ostream& out) const {
  binary::put_f64(out, t_start_);
  binary::put_u64(out, event_);
  binary::put_u64(out, inserted_);
  binary::put_u64(out, deferred_);
  binary::put_u64(out, random_.state());
}

void Pourer::load(std::istream& in) {
  binary::Reader r(in, "checkpoint (pour)");
  t_start_ = r.f64();
  event_ = r.u64();
  inserted_ = r.u64();
  deferred_ = r.u64();
  random_.set_state(r.u64());
}

}  // namespace sfrdem::scenarios
