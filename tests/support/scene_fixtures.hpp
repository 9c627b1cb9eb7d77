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
