#pragma once
// The particles as a struct of arrays: one contiguous array per quantity, indexed by the particle's
// current slot. Slots change when the engine re-sorts or deletes particles; `id` never changes.
#include "engine/vec3.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sfrdem {

// Mobile particles are integrated. Frozen particles never move and count as infinitely heavy in
// contacts (LAMMPS fix freeze). Driven particles follow a prescribed rigid motion (LAMMPS fix move).
enum class Group : std::uint8_t { mobile = 0, frozen = 1, driven = 2 };

const char* group_name(Group g);

struct ParticleState {
  std::uint64_t id = 0;
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  double radius = 0.5;
  double mass = 1.0;
  Group group = Group::mobile;
};

class ParticleStore {
 public:
  std::vector<std::uint64_t> id;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<Group> group;
  std::vector<Vec3> x;
  std::vector<Vec3> v;
  std::vector<Vec3> omega;
  std::vector<Vec3> f;
  std::vector<Vec3> torque;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  // Appends a particle with zero force; returns its slot.
  std::size_t add(const ParticleState& p);
  ParticleState state(std::size_t slot) const;

  // Reorders (and drops) particles: slot k of the result holds old slot new_to_old[k].
  void gather(std::span<const std::uint32_t> new_to_old);
  // The same, one array at a time (k < kArrays), so that the arrays can be gathered concurrently.
  static constexpr int kArrays = 10;
  void gather_array(int k, std::span<const std::uint32_t> new_to_old);

  void reserve(std::size_t n);
  std::uint64_t max_id() const;

  // Memory held per particle by these arrays (capacity, not size).
  static constexpr std::size_t bytes_per_particle() {
    return sizeof(std::uint64_t) + 3 * sizeof(double) + sizeof(Group) + 5 * sizeof(Vec3);
  }
};

// Moment of inertia of a solid sphere, I = 2/5 m R^2 (LAMMPS fix nve/sphere's inertia factor 0.4).
inline constexpr double kSphereInertiaFactor = 0.4;

}  // namespace sfrdem
