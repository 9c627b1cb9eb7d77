#include "io/engine_config.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::io {

Schema engine_schema() {
  Schema s;
  s.text("contact.law", "hertz", {"hertz", "hooke"},
         "contact law: Hertzian (gran/hertz/history) or Hookean (gran/hooke/history) spring-dashpot with history");
  s.text("contact.normalisation", "silbert", {"silbert", "lammps"},
         "Hertz only: coefficients multiply sqrt(overlap/d) (Silbert) or sqrt(overlap R_i R_j/(R_i+R_j)) (LAMMPS)");
  s.number("contact.kn", 2e5, "m g/d", Range::positive(), "normal stiffness");
  s.nullable_number("contact.kt", "m g/d", Range::non_negative(), "tangential stiffness; null means 2/7 kn");
  s.number("contact.gamma_n", 50.0, "1/tau", Range::non_negative(), "normal damping rate per unit effective mass");
  s.number("contact.gamma_t", 0.0, "1/tau", Range::non_negative(),
           "tangential damping rate per unit effective mass (LAMMPS dampflag 1 uses gamma_n/2)");
  s.number("contact.mu", 0.5, "", Range::non_negative(), "particle-particle Coulomb friction coefficient");
  s.number("time.dt", 1e-4, "tau", Range::positive(), "time step");
  s.text("time.integrator", "velocity_verlet", {"velocity_verlet", "symplectic_euler"},
         "time integrator (velocity_verlet is LAMMPS fix nve/sphere)");
  s.boolean("time.allow_unstable_dt", false,
            "run even when dt exceeds 0.4 of the collision time (the stability map's failure line)");
  s.number("neighbor.skin", 0.1, "d", Range::non_negative(), "Verlet skin; lists rebuild when a particle moved half of it");
  s.boolean("neighbor.exclude_rigid_pairs", true,
            "leave frozen-frozen, driven-driven and driven-frozen pairs out of the lists (they never move apart)");
  s.nullable_number("health.max_overlap", "d", Range::positive(),
                    "largest overlap allowed, as a fraction of the smaller diameter; null: 0.05 (Hooke) or 0.1 (Hertz)");
  s.number("health.max_speed", 100.0, "d/tau", Range::positive(), "speed no particle may exceed");
  s.number("health.ke_growth_factor", 10.0, "", Range::at_least(1.0),
           "kinetic energy may not grow more than this within health.ke_window_steps");
  s.integer("health.ke_window_steps", 1000, Range::at_least(0), "window of the kinetic-energy runaway test (0: off)");
  s.text("parallel.runtime", "tbb", {"tbb", "openmp"}, "thread runtime of the step (results are identical)");
  s.text("parallel.cpu_path", "auto", {"auto", "baseline", "avx2", "avx512"},
         "instruction set of the step's hot loops; auto: the widest this CPU has (results are identical)");
  s.vector3("gravity", std::array<double, 3>{0.0, 0.0, -1.0}, "g", "gravitational acceleration");
  return s;
}

namespace {
void add_wall_common(Schema& s, bool with_axis_point) {
  s.text("name", "", {}, "label used in messages and outputs");
  s.nullable_number("mu", "", Range::non_negative(), "wall friction; null: contact.mu");
  s.nullable_number("kn", "m g/d", Range::positive(), "normal stiffness; null: contact.kn");
  s.nullable_number("kt", "m g/d", Range::non_negative(), "tangential stiffness; null: as for the particles");
  s.nullable_number("gamma_n", "1/tau", Range::non_negative(), "normal damping; null: contact.gamma_n");
  s.nullable_number("gamma_t", "1/tau", Range::non_negative(), "tangential damping; null: contact.gamma_t");
  s.vector3("velocity", std::array<double, 3>{0, 0, 0}, "d/tau", "translation velocity of the wall");
  s.vector3("angular_velocity", std::array<double, 3>{0, 0, 0}, "1/tau",
            "rotation about the wall's own axis (plane: its normal) through axis_point");
  if (with_axis_point)
    s.vector3("axis_point", std::array<double, 3>{0, 0, 0}, "d", "a point on the rotation axis");
  s.boolean("acts_on_driven", false, "whether the wall also pushes driven particles (it never moves frozen ones)");
}
}  // namespace

std::map<std::string, std::shared_ptr<const Schema>> wall_variants() {
  auto plane = std::make_shared<Schema>();
  plane->vector3("point", std::nullopt, "d", "a point of the plane");
  plane->vector3("normal", std::nullopt, "", "normal pointing into the granular side (normalised on input)");
  plane->text("hole", "none", {"none", "slot", "circle"}, "an opening in the plane, whose rim is a contact edge");
  plane->vector3("hole_centre", std::array<double, 3>{0, 0, 0}, "d", "centre of the slot or circle (in the plane)");
  plane->vector3("slot_across", std::array<double, 3>{1, 0, 0}, "",
                 "in-plane direction across the slot; the slot runs along the other in-plane direction");
  plane->number("hole_half_width", 0.0, "d", Range::non_negative(), "slot: half its width");
  plane->number("hole_radius", 0.0, "d", Range::non_negative(), "circle: its radius");
  add_wall_common(*plane, /*with_axis_point=*/true);
  auto cylinder = std::make_shared<Schema>();
  cylinder->vector3("axis_point", std::array<double, 3>{0, 0, 0}, "d", "a point on the axis");
  cylinder->vector3("axis", std::array<double, 3>{0, 0, 1}, "", "axis direction (normalised on input)");
  cylinder->number("radius", std::nullopt, "d", Range::positive(), "radius");
  cylinder->text("side", "both", {"inside", "outside", "both"},
                 "which side particles touch (LAMMPS zcylinder acts on both)");
  // A cylinder rotates about its own axis, so its axis_point serves the geometry and the motion.
  add_wall_common(*cylinder, /*with_axis_point=*/false);
  return {{"plane", plane}, {"cylinder", cylinder}};
}

ContactInput contact_input(const Config& config) {
  ContactInput in;
  in.law = config.text("contact.law") == "hooke" ? ContactLawKind::hooke : ContactLawKind::hertz;
  in.silbert = config.text("contact.normalisation") == "silbert";
  auto& c = in.coefficients;
  c.kn = config.number("contact.kn");
  c.kt = config.is_null("contact.kt") ? c.kn * 2.0 / 7.0 : config.number("contact.kt");
  c.gamma_n = config.number("contact.gamma_n");
  c.gamma_t = config.number("contact.gamma_t");
  c.mu = config.number("contact.mu");
  if (c.gamma_t > 0.0 && !(c.kt > 0.0)) config.error("contact.kt", "must be positive when gamma_t is");
  return in;
}

ContactCoefficients engine_coefficients(const ContactInput& input, bool wall) {
  if (input.law == ContactLawKind::hertz && input.silbert)
    return hertz_from_silbert(input.coefficients, wall ? kWallReferenceHertzRadius : kPairReferenceHertzRadius);
  return input.coefficients;
}

SimulationSettings simulation_settings(const Config& config, int threads) {
  SimulationSettings s;
  const ContactInput contact = contact_input(config);
  s.law = contact.law;
  s.pair = engine_coefficients(contact, false);
  s.dt = config.number("time.dt");
  s.integrator = parse_integrator(config.text("time.integrator"));
  s.neighbor.skin = config.number("neighbor.skin");
  s.neighbor.exclude_rigid_pairs = config.boolean("neighbor.exclude_rigid_pairs");
  s.health.max_overlap_fraction =
      config.is_null("health.max_overlap") ? default_overlap_limit(s.law) : config.number("health.max_overlap");
  s.health.max_speed = config.number("health.max_speed");
  s.health.ke_growth_factor = config.number("health.ke_growth_factor");
  s.health.ke_window_steps = static_cast<int>(config.integer("health.ke_window_steps"));
  s.runtime = parse_thread_runtime(config.text("parallel.runtime"));
  s.cpu_path = parse_cpu_path(config.text("parallel.cpu_path"));
  try {
    s.cpu_path = resolve_cpu_path(s.cpu_path);
  } catch (const std::invalid_argument& e) {
    config.error("parallel.cpu_path", e.what());
  }
  s.gravity = config.vector3("gravity");
  s.threads = threads;
  return s;
}

Wall wall_from(const Config& item, const ContactInput& contact, const std::string& where) {
  Wall wall;
  wall.name = item.text("name");
  ContactInput mine = contact;
  auto& c = mine.coefficients;
  if (!item.is_null("kn")) {
    c.kn = item.number("kn");
    if (item.is_null("kt")) c.kt = c.kn * 2.0 / 7.0;
  }
  if (!item.is_null("kt")) c.kt = item.number("kt");
  if (!item.is_null("gamma_n")) c.gamma_n = item.number("gamma_n");
  if (!item.is_null("gamma_t")) c.gamma_t = item.number("gamma_t");
  if (!item.is_null("mu")) c.mu = item.number("mu");
  wall.coefficients = engine_coefficients(mine, true);
  wall.motion.velocity = item.vector3("velocity");
  wall.motion.angular_velocity = item.vector3("angular_velocity");
  wall.motion.axis_point = item.vector3("axis_point");
  wall.acts_on_driven = item.boolean("acts_on_driven");
  const std::string type = item.text("type");
  auto unit = [&](const std::string& key) {
    const Vec3 v = item.vector3(key);
    if (!(v.norm() > 0.0)) item.error(where + "." + key, "must not be the zero vector");
    return Vec3(v.normalized());
  };
  if (type == "plane") {
    PlaneWall plane;
    plane.point = item.vector3("point");
    plane.normal = unit("normal");
    const std::string hole = item.text("hole");
    plane.hole = hole == "slot" ? PlaneWall::Hole::slot : (hole == "circle" ? PlaneWall::Hole::circle : PlaneWall::Hole::none);
    plane.hole_centre = item.vector3("hole_centre");
    plane.hole_half_width = item.number("hole_half_width");
    plane.hole_radius = item.number("hole_radius");
    if (plane.hole == PlaneWall::Hole::slot) {
      Vec3 across = item.vector3("slot_across");
      across -= across.dot(plane.normal) * plane.normal;
      if (!(across.norm() > 1e-12)) item.error(where + ".slot_across", "must not be parallel to the normal");
      plane.slot_across = across.normalized();
      if (!(plane.hole_half_width > 0.0)) item.error(where + ".hole_half_width", "must be positive for a slot");
    }
    if (plane.hole == PlaneWall::Hole::circle && !(plane.hole_radius > 0.0))
      item.error(where + ".hole_radius", "must be positive for a circular hole");
    wall.shape = plane;
  } else {
    CylinderWall cylinder;
    cylinder.axis_point = item.vector3("axis_point");
    cylinder.axis = unit("axis");
    cylinder.radius = item.number("radius");
    const std::string side = item.text("side");
    cylinder.side = side == "inside" ? CylinderWall::Side::inside
                                     : (side == "outside" ? CylinderWall::Side::outside : CylinderWall::Side::both);
    wall.shape = cylinder;
  }
  if (wall.name.empty()) wall.name = where;
  try {
    validate_wall(wall);
  } catch (const std::invalid_argument& e) {
    item.error(where, e.what());
  }
  return wall;
}

std::vector<Wall> walls_from(const Config& config, const std::string& path) {
  const ContactInput contact = contact_input(config);
  std::vector<Wall> walls;
  const auto& list = config.at(path);
  for (std::size_t k = 0; k < list.size(); ++k)
    walls.push_back(wall_from(config.child(list[k]), contact, path + "[" + std::to_string(k) + "]"));
  return walls;
}

}  // namespace sfrdem::io
