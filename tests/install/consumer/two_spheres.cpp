// Two spheres collide head on with LAMMPS's gran/hooke 2e5 NULL 50: their restitution coefficient is
// the damped oscillator's, e_n = exp(-gamma t_c / 2) with t_c = pi / sqrt(kn/m_eff - gamma^2/4), to the
// discrete-time shift of about 0.4 % at 50 steps per contact (docs/physics/dem.md §2.7); the final
// state survives a LAMMPS dump written and read back gzipped. Exit status 0 when all holds.
#include "engine/simulation.hpp"
#include "io/gzip.hpp"
#include "io/lammps_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

int main(int argc, char** argv) {
  using namespace sfrdem;
  SimulationSettings settings;
  settings.law = ContactLawKind::hooke;
  settings.pair = {2e5, 2e5 * 2.0 / 7.0, 50.0, 0.0, 0.5};
  settings.dt = 1e-4;
  settings.gravity = Vec3::Zero();
  Simulation s(settings);
  for (int k : {-1, 1}) {
    ParticleState p;
    p.id = k < 0 ? 1 : 2;
    p.x = Vec3(k * 0.51, 0, 0);
    p.v = Vec3(-k * 1.0, 0, 0);
    s.particles().add(p);
  }
  s.initialise();
  const auto relative_speed = [&] { return s.particles().v[1].x() - s.particles().v[0].x(); };
  const double before = relative_speed();
  s.run(20000);  // 2 tau: the contact (about 0.005 tau) is long over
  const double e_n = -relative_speed() / before;
  const double m_eff = 0.5, kn = 2e5, gamma = 50.0;
  const double t_c = M_PI / std::sqrt(kn / m_eff - gamma * gamma / 4.0);
  const double theory = std::exp(-gamma * t_c / 2.0);
  std::printf("e_n = %.5f, damped oscillator %.5f\n", e_n, theory);
  if (std::fabs(e_n - theory) > 0.005 * theory) return 1;

  const std::string path = std::string(argc > 1 ? argv[1] : ".") + "/two_spheres.lammpstrj.gz";
  std::ostringstream text;
  io::write_lammps_dump(text, {static_cast<long long>(s.step_count()), Vec3(-5, -5, -5), Vec3(5, 5, 5), {false, false, false}},
                        s.particles());
  std::ofstream(path, std::ios::binary) << io::gzip(text.str());
  const io::LammpsParticles back = io::read_lammps_dump(path);
  if (back.particles.size() != 2 || back.timestep != static_cast<long long>(s.step_count())) return 2;
  for (const ParticleState& p : back.particles)
    if (std::fabs(p.v.x() - s.particles().v[p.id == 1 ? 0 : 1].x()) > 1e-12) return 3;
  return 0;
}
