#include "scenarios/scene_schema.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sfrdem::scenarios {

using io::Range;

io::Schema packing_schema(double pour_rate, double pour_z, double settle_time) {
  io::Schema s;
  s.text("packing.method", "pour", {"pour", "generate", "file"},
         "pour as the thesis did; generate a loose random fill of only the kept region and settle it; or "
         "start from a saved packing (packing.file)");
  s.number("packing.pour.rate", pour_rate, "1/tau", Range::positive(), "pour: particles inserted per tau (a Couette wedge: per full container, so the same per area)");
  s.number("packing.pour.z_lo", pour_z - 1.0, "d", Range::any(), "pour: bottom of the insertion slab");
  s.number("packing.pour.z_hi", pour_z + 1.0, "d", Range::any(), "pour: top of the insertion slab");
  s.number("packing.pour.interval", 0.02, "tau", Range::positive(), "pour: time between insertion events");
  s.number("packing.settle_time", settle_time, "tau", Range::non_negative(),
           "pour: settling after the last insertion (the thesis's value by default)");
  s.number("packing.generate.fraction", 0.3, "", {0.0, 0.35, true, true},
           "generate: packing fraction of the loose random fill");
  s.number("packing.settle_ke", 1e-6, "m d^2/tau^2", Range::positive(),
           "generate and file: settle until the kinetic energy per particle is below this");
  s.number("packing.settle_drag", 2.0, "1/tau", Range::positive(),
           "generate and file: viscous drag that brings the fallen packing to rest (removed afterwards)");
  s.number("packing.max_settle_time", 100.0, "tau", Range::positive(),
           "generate and file: give up settling after this long under drag");
  s.text("packing.file", "", {}, "file: a LAMMPS dump of a packing (for example packing.dump from another run); "
                                  "relative to this JSON file; contact histories start from zero");
  s.boolean("packing.save", true, "write the settled packing as packing.dump and packing.json in the results");
  return s;
}

double packing_tau(const io::Config& c, double particles, double base_area) {
  const std::string method = c.text("packing.method");
  if (method == "pour") return particles / c.number("packing.pour.rate") + c.number("packing.settle_time");
  if (method == "file") return 10.0;
  const double d = c.number("particles.diameter");
  const double height = particles * M_PI / 6.0 * d * d * d / (c.number("packing.generate.fraction") * base_area);
  return 2.0 * std::sqrt(2.0 * height) + 10.0;
}

io::Schema output_schema() {
  io::Schema s;
  s.number("output.dump_every", 0.0, "tau", Range::non_negative(), "LAMMPS text dumps in dump/ (0: none)");
  s.number("output.vtk_every", 0.0, "tau", Range::non_negative(), "VTK files in vtk/ for ParaView and OVITO (0: none)");
  s.boolean("output.compress", false,
            "gzip the dumps (dump/*.lammpstrj.gz, as LAMMPS's dump */gz) and zlib-compress the VTK files' arrays "
            "(binary, a third to a quarter of the text); OVITO and ParaView read both");
  s.number("output.checkpoint_every", 20.0, "tau", Range::non_negative(),
           "checkpoints (also written on SIGINT/SIGTERM); 0: only then");
  s.number("output.thermo_every", 1.0, "tau", Range::positive(), "rows of thermo.csv");
  return s;
}

void check_frame_count(const io::Config& c, const std::string& key, double every, double span, const std::string& what) {
  const double frames = span / every;
  if (!(frames <= kMostFrames))
    c.error(key, fmt::format("gives {:.3g} frames over {} ({:.6g} tau); at most {:.0f}: every pair of frames is a "
                             "time block the profiles keep in memory",
                             frames, what, span, kMostFrames));
}

}  // namespace sfrdem::scenarios
