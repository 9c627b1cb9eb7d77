// Exact binary state of a Simulation, for checkpoints: everything that influences later steps.
#include "engine/simulation.hpp"

#include <algorithm>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <type_traits>

namespace sfrdem {

namespace {
constexpr char kMagic[8] = {'S', 'F', 'R', 'D', 'E', 'M', 'S', 'T'};
// 7: the last step's health sample (a resumed run's first checks read it before its first step).
constexpr std::uint32_t kFormatVersion = 7;

template <class T>
void put(std::ostream& out, const T& value) {
  // Plain values and Eigen fixed-size vectors: their bytes are their value.
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
void put_vector(std::ostream& out, const std::vector<T>& values) {
  put<std::uint64_t>(out, values.size());
  if (!values.empty()) out.write(reinterpret_cast<const char*>(values.data()), sizeof(T) * values.size());
}
template <class T>
T get(std::istream& in) {
  T value;
  in.read(reinterpret_cast<char*>(&value), sizeof(T));
  if (!in) throw std::runtime_error("checkpoint is truncated");
  return value;
}
template <class T>
void get_vector(std::istream& in, std::vector<T>& values) {
  const auto n = get<std::uint64_t>(in);
  if (n > (std::uint64_t{1} << 36)) throw std::runtime_error("checkpoint is corrupt (implausible array size)");
  values.resize(n);
  if (n) in.read(reinterpret_cast<char*>(values.data()), sizeof(T) * n);
  if (!in) throw std::runtime_error("checkpoint is truncated");
}
void put_particle(std::ostream& out, const ParticleState& q) {
  put(out, q.id);
  put(out, q.x);
  put(out, q.v);
  put(out, q.omega);
  put(out, q.radius);
  put(out, q.mass);
  put(out, q.group);
}
void put_health(std::ostream& out, const StepHealth& h) {
  put(out, h.max_overlap_fraction);
  put(out, h.overlap_id_i);
  put(out, h.overlap_id_j);
  std::vector<char> wall(h.overlap_wall.begin(), h.overlap_wall.end());
  put_vector(out, wall);
  put(out, h.overlap_position);
  put(out, h.max_speed_squared);
  put(out, h.fastest_id);
  put(out, h.non_finite);
  put(out, h.non_finite_id);
  put(out, h.non_finite_position);
  put(out, h.kinetic_energy);
}
StepHealth get_health(std::istream& in) {
  StepHealth h;
  h.max_overlap_fraction = get<double>(in);
  h.overlap_id_i = get<std::uint64_t>(in);
  h.overlap_id_j = get<std::uint64_t>(in);
  std::vector<char> wall;
  get_vector(in, wall);
  h.overlap_wall.assign(wall.begin(), wall.end());
  h.overlap_position = get<Vec3>(in);
  h.max_speed_squared = get<double>(in);
  h.fastest_id = get<std::uint64_t>(in);
  h.non_finite = get<bool>(in);
  h.non_finite_id = get<std::uint64_t>(in);
  h.non_finite_position = get<Vec3>(in);
  h.kinetic_energy = get<double>(in);
  return h;
}
ParticleState get_particle(std::istream& in) {
  ParticleState q;
  q.id = get<std::uint64_t>(in);
  q.x = get<Vec3>(in);
  q.v = get<Vec3>(in);
  q.omega = get<Vec3>(in);
  q.radius = get<double>(in);
  q.mass = get<double>(in);
  q.group = get<Group>(in);
  return q;
}
}  // namespace

void Simulation::save_state(std::ostream& out) const {
  if (next_begun_) throw std::logic_error("the state is in the middle of a step (a health check failed inside run())");
  out.write(kMagic, sizeof kMagic);
  put(out, kFormatVersion);
  put(out, settings_.dt);
  put(out, settings_.pair);
  put(out, settings_.viscous_damping);
  put(out, time_);
  put(out, step_);
  put(out, removed_);
  put(out, next_id_);
  put(out, rebuild_needed_);
  put<std::int32_t>(out, wall_slots_);
  const auto& p = particles_;
  put_vector(out, p.id);
  put_vector(out, p.radius);
  put_vector(out, p.mass);
  put_vector(out, p.inv_mass);
  put_vector(out, p.group);
  put_vector(out, p.x);
  put_vector(out, p.v);
  put_vector(out, p.omega);
  put_vector(out, p.f);
  put_vector(out, p.torque);
  put_vector(out, wall_shear_);
  put_vector(out, wall_touching_);
  put_vector(out, driven_origin_);
  put_vector(out, driven_start_);
  put_vector(out, x_at_build_);
  put_vector(out, wall_shift_at_build_);
  put_vector(out, list_.offset);
  put_vector(out, list_.partner);
  put_vector(out, list_.shear);
  put_vector(out, list_.touching);
  put(out, layout_.coordinate);
  put(out, layout_.centre);
  put(out, layout_.lo);
  put(out, layout_.width);
  put<std::int32_t>(out, layout_.count);
  put(out, layout_.cyclic);
  put_vector(out, layout_.start);
  put<std::uint64_t>(out, pending_insertions_.size());
  for (const auto& q : pending_insertions_) put_particle(out, q);
  put_vector(out, pending_removal_);
  put(out, stats_);
  const std::vector<HealthMonitor::Sample> window(monitor_.window().begin(), monitor_.window().end());
  put_vector(out, window);
  put(out, monitor_.steps_seen());
  put_health(out, health_);
  if (!out) throw std::runtime_error("could not write the simulation state");
}

void Simulation::load_state(std::istream& in) {
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw std::runtime_error("not an sfrdem state file");
  if (get<std::uint32_t>(in) != kFormatVersion) throw std::runtime_error("state file has another format version");
  settings_.dt = get<double>(in);
  settings_.pair = get<ContactCoefficients>(in);
  settings_.viscous_damping = get<double>(in);
  time_ = get<double>(in);
  next_begun_ = false;
  step_ = get<std::uint64_t>(in);
  removed_ = get<std::uint64_t>(in);
  next_id_ = get<std::uint64_t>(in);
  rebuild_needed_ = get<bool>(in);
  if (get<std::int32_t>(in) != wall_slots_)
    throw std::runtime_error("state file was written for another set of walls");
  auto& p = particles_;
  get_vector(in, p.id);
  get_vector(in, p.radius);
  get_vector(in, p.mass);
  get_vector(in, p.inv_mass);
  get_vector(in, p.group);
  get_vector(in, p.x);
  get_vector(in, p.v);
  get_vector(in, p.omega);
  get_vector(in, p.f);
  get_vector(in, p.torque);
  get_vector(in, wall_shear_);
  get_vector(in, wall_touching_);
  get_vector(in, driven_origin_);
  get_vector(in, driven_start_);
  get_vector(in, x_at_build_);
  get_vector(in, wall_shift_at_build_);
  get_vector(in, list_.offset);
  get_vector(in, list_.partner);
  get_vector(in, list_.shear);
  get_vector(in, list_.touching);
  layout_.coordinate = get<BlockCoordinate>(in);
  layout_.centre = get<Vec3>(in);
  layout_.lo = get<double>(in);
  layout_.width = get<double>(in);
  layout_.count = get<std::int32_t>(in);
  layout_.cyclic = get<bool>(in);
  get_vector(in, layout_.start);
  pending_insertions_.resize(get<std::uint64_t>(in));
  for (auto& q : pending_insertions_) q = get_particle(in);
  get_vector(in, pending_removal_);
  removals_pending_ = std::find(pending_removal_.begin(), pending_removal_.end(), 1) != pending_removal_.end();
  stats_ = get<RunStatistics>(in);
  std::vector<HealthMonitor::Sample> window;
  get_vector(in, window);
  const auto steps_seen = get<std::uint64_t>(in);
  monitor_.restore(std::deque<HealthMonitor::Sample>(window.begin(), window.end()), steps_seen);
  health_ = get_health(in);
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
