#pragma once
// Tiny versions of the chapter's scenes, seconds each (quick_silo about one), for the scene, campaign
// and program tests.
#include <nlohmann/json.hpp>

namespace sfrdem::testing {

// 150 particles between walls at +-5 d: packing, drain and measurement in well under a second.
inline nlohmann::json quick_silo() {
  return nlohmann::json::parse(R"({
    "scenario": "silo",
    "time": {"dt": 2e-4},
    "geometry": {"half_width": 5, "depth": 3, "orifice_half_width": 1.5},
    "particles": {"count": 150},
    "packing": {"method": "generate", "generate": {"fraction": 0.34}, "settle_ke": 1e-4},
    "drain": {"duration": 3},
    "measure": {"window_start": 1, "window_end": 3, "blocks": 2, "snapshot_every": 0.5,
                "heights": [1.5, 3], "width_heights": [1, 2, 3], "write_snapshots": false},
    "output": {"checkpoint_every": 1, "thermo_every": 0.5}
  })");
}

inline nlohmann::json tiny_silo() {
  return nlohmann::json::parse(R"({
    "scenario": "silo",
    "time": {"dt": 2e-4},
    "geometry": {"half_width": 6, "depth": 3, "orifice_half_width": 1.5},
    "particles": {"count": 400},
    "packing": {"method": "generate", "generate": {"fraction": 0.34}, "settle_ke": 1e-4},
    "drain": {"duration": 8},
    "measure": {"window_start": 2, "window_end": 8, "blocks": 4, "snapshot_every": 0.5,
                "heights": [2, 4], "width_heights": [2, 3, 4, 5]},
    "output": {"checkpoint_every": 4, "thermo_every": 0.5}
  })");
}

inline nlohmann::json tiny_couette() {
  return nlohmann::json::parse(R"({
    "scenario": "couette",
    "time": {"dt": 2e-4},
    "geometry": {"container_radius": 17, "inner_radius": 10, "outer_radius": 15, "band_thickness": 2,
                 "frozen_thickness": 2, "wedge_angle": 60},
    "particles": {"count": 4600},
    "packing": {"method": "generate", "settle_ke": 1e-4},
    "shear": {"angular_velocity": 0.1, "duration": 8},
    "measure": {"window_start": 2, "window_end": 8, "blocks": 4, "snapshot_every": 0.5,
                "slice_lo": 1, "slice_hi": 3.5, "height_slices": [1, 2], "fit_lo": 11, "fit_hi": 14},
    "output": {"checkpoint_every": 4, "dump_every": 1, "thermo_every": 0.5}
  })");
}

// A rotating drum from the box scene alone (examples/drum-small.json, shorter): a cylinder of radius
// 10 d about the periodic y axis, turning at 0.05/tau (Froude number omega^2 R / g = 0.025, the
// rolling regime), 605 spheres dropped from a lattice; a dump every 5000 steps (4.6 tau).
inline nlohmann::json small_drum(double wall_friction, double duration) {
  nlohmann::json drum = nlohmann::json::parse(R"({
    "scenario": "box",
    "box": {"lo": [-11, 0, -11], "hi": [11, 6, 11], "periodic": [false, true, false]},
    "walls": [{"type": "cylinder", "name": "drum", "axis_point": [0, 0, 0], "axis": [0, 1, 0], "radius": 10,
               "side": "inside", "angular_velocity": [0, 0.05, 0]}],
    "particles": {"source": "lattice",
                  "lattice": {"lo": [-6.5, 0, -6.5], "hi": [6.5, 6, 6.5], "spacing": 1.1, "jitter": 0.02, "speed": 0.05}},
    "contact": {"law": "hertz", "mu": 0.5},
    "time": {"dt": 9.24e-4},
    "output": {"thermo_every": 1000, "dump_every": 5000, "checkpoint_every": 5}
  })");
  drum["walls"][0]["mu"] = wall_friction;
  drum["run"]["duration"] = duration;
  return drum;
}

// `scene` (tiny_silo or tiny_couette) cut to a window of one pair of frames at its end, from `start`
// to `start` + 0.5 tau, with no checkpoints: too short for the blocked jackknife to give an error.
inline nlohmann::json with_one_frame_pair_window(nlohmann::json scene, double start) {
  scene[scene["scenario"] == "silo" ? "drain" : "shear"]["duration"] = start + 0.5;
  scene["measure"]["window_start"] = start;
  scene["measure"]["window_end"] = start + 0.5;
  scene["measure"].erase("blocks");
  scene["output"] = {{"checkpoint_every", 0}};
  return scene;
}

}  // namespace sfrdem::testing
