#pragma once
// The configuration keys every scene shares (contact law, time step, neighbour search, health
// limits, walls), and their translation into engine settings.
#include "engine/simulation.hpp"
#include "io/config.hpp"
#include "io/schema.hpp"

#include <vector>

namespace sfrdem::io {

// Keys: contact.*, time.*, neighbor.*, health.*, parallel.*, gravity.
Schema engine_schema();
// Item schemas for a "walls" object list: "plane" and "cylinder".
std::map<std::string, std::shared_ptr<const Schema>> wall_variants();

// The contact law's coefficients as the user gave them (Silbert or LAMMPS normalisation).
struct ContactInput {
  ContactLawKind law;
  bool silbert;  // Hertz coefficients in Silbert's normalisation
  ContactCoefficients coefficients;
};
ContactInput contact_input(const Config& config);
// Converts user coefficients to the engine's (LAMMPS) normalisation for pairs or for walls.
ContactCoefficients engine_coefficients(const ContactInput& input, bool wall);

SimulationSettings simulation_settings(const Config& config, int threads);
// Each item of the list at `path` becomes a wall; unset coefficients come from the contact law.
std::vector<Wall> walls_from(const Config& config, const std::string& path);
Wall wall_from(const Config& item, const ContactInput& contact, const std::string& where);

}  // namespace sfrdem::io
