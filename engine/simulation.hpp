#pragma once
// The DEM engine: particles, one contact law, walls, periodic boundaries, the frozen and driven
// groups, and the time loop (velocity Verlet as LAMMPS fix nve/sphere, docs/physics/dem.md §3).
// A scenario builds a Simulation, then calls step() and reads the particles between steps.
#include "engine/block_layout.hpp"
#include "engine/boundaries.hpp"
#include "engine/contact_law.hpp"
#include "engine/cpu_path.hpp"
#include "engine/health_check.hpp"
#include "engine/list_builder.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "engine/run_statistics.hpp"
#include "engine/walls.hpp"

#include <bit>

#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

namespace sfrdem {

// How the driven group moves: rigid rotation about an axis through `centre` plus a translation,
// counted from the moment each particle joined the group. Its particles' spins are set to the angular
// velocity, as LAMMPS fix move rotate does. In a wedge, the axis must be the wedge's.
struct DrivenMotion {
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double angular_velocity = 0.0;
  Vec3 velocity = Vec3::Zero();
};

enum class Integrator {
  velocity_verlet,   // LAMMPS fix nve/sphere: half kick, drift, forces, half kick
  symplectic_euler,  // drift with the current velocity, forces, then a full kick
};

Integrator parse_integrator(const std::string& name);
const char* integrator_name(Integrator integrator);

struct NeighborSettings {
  double skin = 0.1;
  bool exclude_rigid_pairs = true;  // frozen-frozen, driven-driven and driven-frozen pairs never move apart
  int max_blocks = 64;
  int min_particles_per_block = 200;
};

struct SimulationSettings {
  double dt = 1e-4;
  Vec3 gravity = Vec3(0.0, 0.0, -1.0);
  ContactLawKind law = ContactLawKind::hertz;
  ContactCoefficients pair;  // in the law's LAMMPS normalisation
  Integrator integrator = Integrator::velocity_verlet;
  NeighborSettings neighbor;
  HealthLimits health;
  double reference_impact_speed = 1.0;  // for the collision time quoted in diagnoses
  // Viscous drag on mobile particles, F = -c m v and T = -c I omega (LAMMPS fix viscous, plus spin):
  // a preparation aid that brings a packing to rest; zero in every measured phase.
  double viscous_damping = 0.0;
  int threads = 1;
  ThreadRuntime runtime = ThreadRuntime::tbb;
  // The instruction set of the hot loops (cpu_path.hpp); the constructor resolves `automatic`.
  CpuPath cpu_path = CpuPath::automatic;
};

struct PairBatch;

class Simulation {
 public:
  explicit Simulation(SimulationSettings settings);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  const SimulationSettings& settings() const { return settings_; }
  ParticleStore& particles() { return particles_; }
  const ParticleStore& particles() const { return particles_; }
  Boundaries& boundaries() { return boundaries_; }
  const Boundaries& boundaries() const { return boundaries_; }
  DrivenMotion& driven_motion() { return driven_; }
  const std::vector<Wall>& walls() const { return walls_; }
  // Walls may be changed freely before initialise(); after it, only through the two setters below,
  // since each rebuild lists the particles near each wall (which a moved wall would invalidate).
  Wall& wall(std::size_t k);
  void set_wall_enabled(std::size_t k, bool enabled);
  void set_hole_open(std::size_t k, bool open);  // a plane wall's hole
  // Walls may be added before initialise() only.
  void add_wall(Wall wall);
  const NeighborList& neighbors() const { return list_; }
  const BlockLayout& blocks() const { return layout_; }

  // Builds the neighbour lists and computes the forces of the initial state without touching the
  // tangential histories (the LAMMPS "setup" force call).
  void initialise();
  bool initialised() const { return initialised_; }
  void step();
  // `steps` steps, giving exactly the bits of as many calls of step(). Faster: each step but the last
  // begins the next one (first half kick, drift) block by block while the block is still in cache,
  // which saves a pass over the particles. Should a step's health check fail inside run(), the
  // particles are left so begun (positions and half-kicked velocities of the next step).
  void run(std::uint64_t steps);

  double time() const { return time_; }
  std::uint64_t step_count() const { return step_; }
  double dt() const { return settings_.dt; }
  // Changing dt keeps the state; the next step uses the new value.
  void set_dt(double dt);
  void set_pair_friction(double mu);
  void set_viscous_damping(double rate);

  // Particle changes take effect at the next neighbour rebuild, which they force at the next step.
  void insert(const ParticleState& p);
  void remove_where(const std::function<bool(std::size_t slot)>& predicate);
  // Regroups particles (for example when a Couette packing becomes a shear cell): frozen and driven
  // particles get zero velocity and spin until the driven motion sets them.
  void set_group(std::size_t slot, Group g);
  std::uint64_t removed_count() const { return removed_; }
  std::uint64_t next_id() const { return next_id_; }

  const RunStatistics& statistics() const { return stats_; }
  const StepHealth& last_health() const { return health_; }
  TimeStepContext time_step_context() const;
  double kinetic_energy() const;  // mobile particles, translation and rotation
  // Energy stored in the contact springs (normal and tangential, pairs and walls). Exact for the
  // normal springs; the tangential part is 1/2 k_t f |s|^2 with the current Hertz factor f.
  double elastic_energy() const;
  // Forces a neighbour rebuild (with re-sorting) at the next step.
  void request_rebuild() { rebuild_needed_ = true; }
  // For benchmarks and diagnostics: rebuild the neighbour lists now, or recompute the forces of the
  // current state without integrating or touching the histories (the set-up force call).
  void rebuild_neighbours();
  void evaluate_forces();
  std::size_t bytes_per_particle() const;

  // Exact binary state (particles, histories, lists, clocks): a restored simulation continues
  // bit for bit. Settings, walls and boundaries are rebuilt by the caller from the same input.
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);

 private:
  // The checkpointed state as one list of fields, which save_state writes and load_state reads
  // through the same code (simulation_state.cpp): Self is a const Simulation or a Simulation.
  template <class Fields, class Self>
  static void state_fields(Fields& f, Self& s);
  void advance(bool begin_next);
  template <class Law> void compute_forces(bool update_history, bool integrate, bool begin_next);
  template <class Law, bool kUpdateHistory> void compute_block_pairs(const Law& law, int block);
  // Walls, gravity and the second half kick of one block; with begin_next also the first half of
  // the next step (inside run()).
  template <class Law>
  void finish_block(const Law& law, int block, bool update_history, bool integrate, bool begin_next);
  template <bool kBeginNext> void end_and_begin_step(int block, bool integrate);
  void initial_integrate();
  void drift_block(int b);  // the first half of the step for one block: kick, drift, cleared forces
  double place_driven(int b);
  void dispatch_forces(bool update_history, bool integrate, bool begin_next = false);
  // A neighbour rebuild (simulation_rebuild.cpp) and its steps, in order.
  void rebuild();
  void apply_insertions();
  std::vector<std::uint8_t> bring_into_domain();  // the image code that brought each slot back
  std::vector<std::uint32_t> kept_slots();        // the slots not being removed
  BlockLayout plan_layout(const std::vector<std::uint32_t>& order);  // and the grid's geometry
  // Returns each new slot's grid cell.
  std::vector<int> sort_by_block_and_cell(std::vector<std::uint32_t>& order, BlockLayout& layout) const;
  std::vector<std::uint8_t> reorder_particles(const std::vector<std::uint32_t>& order,
                                              const std::vector<std::uint8_t>& remap);
  void transfer_history(const NeighborList& old_list, const std::vector<std::uint32_t>& new_to_old,
                        const std::vector<std::uint8_t>& remap_code);
  void select_wall_candidates();
  // Clears particle i's histories in the slots of `wall_bits` (a wall's Wall::history_bits()); a
  // no-op, reading one mask, when it holds none there.
  void forget_wall_history(std::uint32_t i, std::uint32_t wall_bits) {
    std::uint32_t& bits = wall_touching_[i];
    if (!(bits & wall_bits)) return;
    for (int s = std::countr_zero(wall_bits); s < 32 && ((wall_bits >> s) & 1u); ++s)
      wall_shear_[std::size_t{i} * wall_slots_ + s].setZero();
    bits &= ~wall_bits;
  }
  double largest_wall_shift() const;
  void reduce_health();

  SimulationSettings settings_;
  ParticleStore particles_;
  Boundaries boundaries_;
  std::vector<Wall> walls_;
  int wall_slots_ = 0;
  std::vector<Vec3> wall_shear_;  // particle-major: wall_slots_ entries per particle
  std::vector<std::uint32_t> wall_touching_;  // per particle, bit s: wall history slot s is in use
  // Per block and wall (index block * walls + wall): the slots within one skin of the wall at the
  // last rebuild, the only ones that can touch it before the next (which comes once a particle or
  // a wall has moved half a skin). Most particles are far from every wall and cost nothing.
  std::vector<std::vector<std::uint32_t>> wall_candidates_;
  std::vector<Vec3> wall_shift_at_build_;  // per wall: its displacement at the last rebuild
  std::vector<Vec3> driven_origin_;  // per particle: position when it joined the driven group
  std::vector<double> driven_start_; // and the time it joined
  DrivenMotion driven_;
  std::unique_ptr<Parallel> parallel_;  // behind a pointer so that a Simulation can be moved
  BlockLayout layout_;
  ListBuilder list_builder_;
  NeighborList list_;
  std::vector<Vec3> x_at_build_;
  HealthMonitor monitor_;

  // Partial results of one block in one step; padded so that blocks never share a cache line.
  struct alignas(64) BlockTally {
    double max_overlap_fraction = 0.0;
    std::uint32_t overlap_i = 0, overlap_j = 0;
    int overlap_wall = -1;  // >= 0: the overlap was against this wall
    double max_speed_squared = 0.0;
    bool non_finite = false;
    double kinetic_energy = 0.0;
    std::uint64_t touching = 0;
    std::uint64_t wall_contacts = 0;
    double max_displacement_squared = 0.0;
  };
  std::vector<BlockTally> tallies_;
  std::vector<std::unique_ptr<PairBatch>> batches_;  // one per block: blocks run concurrently

  std::vector<ParticleState> pending_insertions_;
  std::vector<std::uint8_t> pending_removal_;  // per slot
  bool removals_pending_ = false;
  bool rebuild_needed_ = true;
  bool initialised_ = false;
  bool next_begun_ = false;  // inside run(): the last force pass already began this step

  double time_ = 0.0;
  std::uint64_t step_ = 0;
  std::uint64_t removed_ = 0;
  std::uint64_t next_id_ = 1;
  RunStatistics stats_;
  StepHealth health_;
};

}  // namespace sfrdem
