#pragma once
// Keys shared by the chapter's scenes: the packing (pour, generator or file) and the run's outputs.
#include "io/config.hpp"
#include "io/schema.hpp"

namespace sfrdem::scenarios {

// packing.*: method (pour | generate | file), pour.* (rate, region heights, interval), settle time,
// the generator's loose fraction and kinetic-energy threshold, file, save.
io::Schema packing_schema(double pour_rate, double pour_z, double settle_time);
// Simulated time (tau) the packing takes, to estimate a run's cost: the pour and its settle, or the
// generator's fall from its loose fill (twice the free-fall time) and about ten tau of settling.
double packing_tau(const io::Config& config, double particles, double base_area);

// output.*: intervals of dumps, VTK and checkpoints in tau.
io::Schema output_schema();

// The most frames a scene's displacement method may take over a span: each pair of frames is a time
// block whose bins the profiles keep in memory (the thesis's shear takes 550, its silo 40).
inline constexpr double kMostFrames = 1e5;
// Refuses (io::ConfigError on `key`) a frame interval `every` that gives more than kMostFrames
// frames over `span` tau ("the shear", "the window").
void check_frame_count(const io::Config& c, const std::string& key, double every, double span, const std::string& what);

}  // namespace sfrdem::scenarios
