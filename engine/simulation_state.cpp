// Exact binary state of a Simulation, for checkpoints: everything that influences later steps. The
// fields are listed once (Simulation::state_fields); saving walks the list with StateOut, loading
// with StateIn, so the two can never disagree about order or width.
#include "engine/simulation.hpp"

#include <algorithm>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sfrdem {

namespace {
constexpr char kMagic[8] = {'S', 'F', 'R', 'D', 'E', 'M', 'S', 'T'};
// 7: the last step's health sample (a resumed run's first checks read it before its first step).
constexpr std::uint32_t kFormatVersion = 7;

// Writes each field as its bytes (plain values and Eigen fixed-size vectors: their bytes are their
// value), arrays with their length first.
struct StateOut {
  std::ostream& out;

  template <class T>
  void value(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& values) {
    value<std::uint64_t>(values.size());
    if (!values.empty()) out.write(reinterpret_cast<const char*>(values.data()), sizeof(T) * values.size());
  }
  void int32(int v) { value<std::int32_t>(v); }
  // A count that load_state requires to equal the simulation's own (its walls).
  void same_int32(int v, const char*) { int32(v); }
  void text(const std::string& s) { array(std::vector<char>(s.begin(), s.end())); }
  template <class T, class Each>
  void records(const std::vector<T>& items, Each each) {
    value<std::uint64_t>(items.size());
    for (const T& item : items) each(*this, item);
  }
  void monitor(const HealthMonitor& m) {
    array(std::vector<HealthMonitor::Sample>(m.window().begin(), m.window().end()));
    value(m.steps_seen());
  }
};

// Reads the fields back in the same order, refusing a short or implausible file.
struct StateIn {
  std::istream& in;

  template <class T>
  void value(T& v) {
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in) throw std::runtime_error("checkpoint is truncated");
  }
  // An array's length, checked so that a corrupt count cannot ask for an absurd allocation.
  std::uint64_t count() {
    std::uint64_t n = 0;
    value(n);
    if (n > (std::uint64_t{1} << 36)) throw std::runtime_error("checkpoint is corrupt (implausible array size)");
    return n;
  }
  template <class T>
  void array(std::vector<T>& values) {
    const std::uint64_t n = count();
    values.resize(n);
    if (n) in.read(reinterpret_cast<char*>(values.data()), sizeof(T) * n);
    if (!in) throw std::runtime_error("checkpoint is truncated");
  }
  void int32(int& v) {
    std::int32_t x = 0;
    value(x);
    v = x;
  }
  void same_int32(int v, const char* mismatch) {
    std::int32_t x = 0;
    value(x);
    if (x != v) throw std::runtime_error(mismatch);
  }
  void text(std::string& s) {
    std::vector<char> chars;
    array(chars);
    s.assign(chars.begin(), chars.end());
  }
  template <class T, class Each>
  void records(std::vector<T>& items, Each each) {
    items.resize(count());
    for (T& item : items) each(*this, item);
  }
  void monitor(HealthMonitor& m) {
    std::vector<HealthMonitor::Sample> window;
    array(window);
    std::uint64_t steps_seen = 0;
    value(steps_seen);
    m.restore(std::deque<HealthMonitor::Sample>(window.begin(), window.end()), steps_seen);
  }
};

// A particle waiting to be inserted, field by field (the struct's padding is not state).
template <class Fields, class Particle>
void particle_fields(Fields& f, Particle& q) {
  f.value(q.id);
  f.value(q.x);
  f.value(q.v);
  f.value(q.omega);
  f.value(q.radius);
  f.value(q.mass);
  f.value(q.group);
}

template <class Fields, class Health>
void health_fields(Fields& f, Health& h) {
  f.value(h.max_overlap_fraction);
  f.value(h.overlap_id_i);
  f.value(h.overlap_id_j);
  f.text(h.overlap_wall);
  f.value(h.overlap_position);
  f.value(h.max_speed_squared);
  f.value(h.fastest_id);
  f.value(h.non_finite);
  f.value(h.non_finite_id);
  f.value(h.non_finite_position);
  f.value(h.kinetic_energy);
}
}  // namespace

template <class Fields, class Self>
void Simulation::state_fields(Fields& f, Self& s) {
  f.value(s.settings_.dt);
  f.value(s.settings_.pair);
  f.value(s.settings_.viscous_damping);
  f.value(s.time_);
  f.value(s.step_);
  f.value(s.removed_);
  f.value(s.next_id_);
  f.value(s.rebuild_needed_);
  f.same_int32(s.wall_slots_, "state file was written for another set of walls");
  auto& p = s.particles_;
  f.array(p.id);
  f.array(p.radius);
  f.array(p.mass);
  f.array(p.inv_mass);
  f.array(p.group);
  f.array(p.x);
  f.array(p.v);
  f.array(p.omega);
  f.array(p.f);
  f.array(p.torque);
  f.array(s.wall_shear_);
  f.array(s.wall_touching_);
  f.array(s.driven_origin_);
  f.array(s.driven_start_);
  f.array(s.x_at_build_);
  f.array(s.wall_shift_at_build_);
  f.array(s.list_.offset);
  f.array(s.list_.partner);
  f.array(s.list_.shear);
  f.array(s.list_.touching);
  f.value(s.layout_.coordinate);
  f.value(s.layout_.centre);
  f.value(s.layout_.lo);
  f.value(s.layout_.width);
  f.int32(s.layout_.count);
  f.value(s.layout_.cyclic);
  f.array(s.layout_.start);
  f.records(s.pending_insertions_, [](auto& fields, auto& q) { particle_fields(fields, q); });
  f.array(s.pending_removal_);
  f.value(s.stats_);
  f.monitor(s.monitor_);
  health_fields(f, s.health_);
}

void Simulation::save_state(std::ostream& out) const {
  if (next_begun_) throw std::logic_error("the state is in the middle of a step (a health check failed inside run())");
  out.write(kMagic, sizeof kMagic);
  StateOut fields{out};
  fields.value(kFormatVersion);
  state_fields(fields, *this);
  if (!out) throw std::runtime_error("could not write the simulation state");
}

void Simulation::load_state(std::istream& in) {
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw std::runtime_error("not an sfrdem state file");
  StateIn fields{in};
  std::uint32_t version = 0;
  fields.value(version);
  if (version != kFormatVersion) throw std::runtime_error("state file has another format version");
  state_fields(fields, *this);
  next_begun_ = false;
  removals_pending_ = std::find(pending_removal_.begin(), pending_removal_.end(), 1) != pending_removal_.end();
  const auto& p = particles_;
  const std::size_t n = p.id.size();
  if (p.x.size() != n || x_at_build_.size() != n || list_.offset.size() != n + 1 || wall_shear_.size() != n * wall_slots_ || wall_touching_.size() != n || driven_origin_.size() != n || driven_start_.size() != n ||
      layout_.start.size() != static_cast<std::size_t>(layout_.count) + 1 || layout_.start.back() != n ||
      !std::is_sorted(list_.offset.begin(), list_.offset.end()) || list_.offset.back() != list_.partner.size() ||
      list_.shear.size() != list_.partner.size() || list_.touching.size() != list_.partner.size())
    throw std::runtime_error("state file is inconsistent");
  if (wall_shift_at_build_.size() != walls_.size()) throw std::runtime_error("state file was written for another set of walls");
  list_.assign_owners();
  select_wall_candidates();
  tallies_.assign(layout_.count, BlockTally{});
  initialised_ = true;
}

}  // namespace sfrdem
