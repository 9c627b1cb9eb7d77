#include "engine/particle_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace sfrdem {

const char* group_name(Group g) {
  switch (g) {
    case Group::mobile: return "mobile";
    case Group::frozen: return "frozen";
    case Group::driven: return "driven";
  }
  return "?";
}

std::size_t ParticleStore::add(const ParticleState& p) {
  if (!(p.radius > 0.0) || !(p.mass > 0.0)) throw std::invalid_argument("particle radius and mass must be positive");
  id.push_back(p.id);
  radius.push_back(p.radius);
  mass.push_back(p.mass);
  inv_mass.push_back(1.0 / p.mass);
  group.push_back(p.group);
  x.push_back(p.x);
  v.push_back(p.v);
  omega.push_back(p.omega);
  f.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  return id.size() - 1;
}

ParticleState ParticleStore::state(std::size_t slot) const {
  return {id[slot], x[slot], v[slot], omega[slot], radius[slot], mass[slot], group[slot]};
}

namespace {
template <class T>
void gather_into(std::vector<T>& values, std::span<const std::uint32_t> new_to_old) {
  std::vector<T> out(new_to_old.size());
  for (std::size_t k = 0; k < new_to_old.size(); ++k) out[k] = values[new_to_old[k]];
  values.swap(out);
}
}  // namespace

void ParticleStore::gather(std::span<const std::uint32_t> new_to_old) {
  for (int k = 0; k < kArrays; ++k) gather_array(k, new_to_old);
}

void ParticleStore::gather_array(int k, std::span<const std::uint32_t> new_to_old) {
  switch (k) {
    case 0: return gather_into(id, new_to_old);
    case 1: return gather_into(radius, new_to_old);
    case 2: return gather_into(mass, new_to_old);
    case 3: return gather_into(inv_mass, new_to_old);
    case 4: return gather_into(group, new_to_old);
    case 5: return gather_into(x, new_to_old);
    case 6: return gather_into(v, new_to_old);
    case 7: return gather_into(omega, new_to_old);
    case 8: return gather_into(f, new_to_old);
    case 9: return gather_into(torque, new_to_old);
  }
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  group.reserve(n);
  x.reserve(n);
  v.reserve(n);
  omega.reserve(n);
  f.reserve(n);
  torque.reserve(n);
}

std::uint64_t ParticleStore::max_id() const {
  return id.empty() ? 0 : *std::max_element(id.begin(), id.end());
}

}  // namespace sfrdem
