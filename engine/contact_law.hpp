#pragma once
// Contact laws of the Silbert et al. (2001) family, as small value types. The hot loops are templates
// over the law, so the choice costs nothing per contact. One law object serves particle pairs and
// walls alike; a wall simply gets its own coefficients (its own friction, for instance).
//
// Coefficients are stored in LAMMPS's normalisation (pair_style gran/hooke/history and
// gran/hertz/history, 20220106): every force term of the Hertz law is multiplied by
// sqrt(overlap * R_hertz), with R_hertz = R_i R_j / (R_i + R_j) for a pair and R for a flat wall.
#include <string>

namespace sfrdem {

struct ContactCoefficients {
  double kn = 2e5;        // normal stiffness
  double kt = 2e5 * 2.0 / 7.0;  // tangential (history) stiffness
  double gamma_n = 50.0;  // normal damping rate, per unit effective mass
  double gamma_t = 0.0;   // tangential damping rate, per unit effective mass
  double mu = 0.5;        // Coulomb friction coefficient
};

enum class ContactLawKind { hooke, hertz };

const char* law_name(ContactLawKind kind);

struct HookeHistoryLaw {
  static constexpr ContactLawKind kind = ContactLawKind::hooke;
  ContactCoefficients c;
  // Factor multiplying every force term; 1 for the linear spring.
  static double force_factor(double /*overlap*/, double /*hertz_radius*/) { return 1.0; }
};

struct HertzHistoryLaw {
  static constexpr ContactLawKind kind = ContactLawKind::hertz;
  ContactCoefficients c;
  static double force_factor(double overlap, double hertz_radius);
};

inline double HertzHistoryLaw::force_factor(double overlap, double hertz_radius) {
  return __builtin_sqrt(overlap * hertz_radius);
}

// The same factor for a law chosen at run time (energy books and diagnostics, not the hot loops).
inline double force_factor(ContactLawKind kind, double overlap, double hertz_radius) {
  return kind == ContactLawKind::hooke ? HookeHistoryLaw::force_factor(overlap, hertz_radius)
                                       : HertzHistoryLaw::force_factor(overlap, hertz_radius);
}

// Silbert's normalisation multiplies the Hertz terms by sqrt(overlap / d) with d the unit diameter,
// which for equal unit spheres is 2x (pairs) and sqrt(2)x (flat walls) the LAMMPS factor
// (docs/physics/dem.md §2.5). Converting keeps the physics of a monodisperse packing identical and
// extends it to polydisperse ones the way LAMMPS does.
ContactCoefficients hertz_from_silbert(const ContactCoefficients& silbert, double reference_hertz_radius);

// Reference Hertz radii of a unit-diameter sphere: against an equal sphere and against a flat wall.
inline constexpr double kPairReferenceHertzRadius = 0.25;
inline constexpr double kWallReferenceHertzRadius = 0.5;

// Derived time scales, used in diagnostics and the dt rule (docs/physics/dem.md §2.7).
struct CollisionScales {
  double collision_time;     // duration of a binary collision at the reference impact speed
  double restitution;        // normal coefficient of restitution (Hooke: exact; Hertz: not computed, NaN)
  double critical_step;      // velocity Verlet stability limit 2/omega0 of one contact
};

// Hooke: exact damped-oscillator values. Hertz: undamped contact at `impact_speed`, with the
// stiffness evaluated at the resulting peak overlap.
CollisionScales collision_scales(ContactLawKind kind, const ContactCoefficients& c, double effective_mass,
                                 double hertz_radius, double impact_speed);

}  // namespace sfrdem
