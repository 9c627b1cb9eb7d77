#!/usr/bin/env python3
"""The identical-input check of docs/validation.md: Debian's LAMMPS and sfrdem shear the same settled
packing (the half-size couette-small cell of the peer scenes: 15,000 spheres between r = 17.5 d and
32.5 d on a frictionless floor; Hooke with history 2e5 NULL 50 NULL 0.5 1, dt 1e-4 tau), with the band
r < 20 d turning at omega = 0.01/tau and r > 30 d frozen, and both runs are measured by the same code:
sfrdem measures its own frames in situ, and LAMMPS's dumps with `sfrdem measure`. The script prints and
writes the half-widths and the profiles bin by bin, each with its blocked-jackknife error.

    python3 tools/lammps_reference/couette_small.py --packing PATH/couette_settled.dump.gz \\
        [--sfrdem build/sfrdem] [--out results/lammps-couette-small] [--ranks 2] [--threads 2] [--duration 150]

The packing is a LAMMPS text dump (ITEM: ATOMS id type x y z vx vy vz radius); the project ships none
(the peers' copy lives outside it). Needs `lmp` and `mpirun` (Debian packages lammps, openmpi-bin)."""
import json
import math
import os
import sys

from identical_input import combined_z, number, parse_arguments, read_dump, run_both, write_data, write_packing_dump

OMEGA = 0.01
R_BAND, R_FROZEN, R_LO, R_HI = 20.0, 30.0, 17.5, 32.5
DT = 1e-4


LAMMPS_INPUT = """units lj
atom_style sphere
boundary f f f
newton off
comm_modify vel yes
read_data couette.data
pair_style gran/hooke/history 200000 NULL 50 NULL 0.5 1
pair_coeff * *
timestep {dt}
neighbor 0.1 bin
neigh_modify delay 0
region band cylinder z 0 0 {r_band} -10 100 units box
region frozen cylinder z 0 0 {r_frozen} -10 100 side out units box
group band region band
group frozen region frozen
group mobile subtract all band frozen
neigh_modify exclude group frozen frozen exclude group band band exclude group band frozen
velocity frozen set 0 0 0
fix gravity all gravity 1.0 vector 0 0 -1
fix floor mobile wall/gran hooke/history 200000 NULL 50 NULL 0.0 1 zplane 0.0 NULL
fix integrate mobile nve/sphere
fix freeze frozen freeze
fix turn band move rotate 0 0 0 0 0 1 {period} units box
dump frames all custom {every} frames/dump.*.txt id x y z
thermo 10000
run {steps}
"""


def sfrdem_scene(packing, duration, window):
    return {
        "scenario": "couette",
        "geometry": {"container_radius": R_HI, "inner_radius": R_BAND, "outer_radius": R_FROZEN,
                     "band_thickness": R_BAND - R_LO, "frozen_thickness": R_HI - R_FROZEN, "wedge_angle": 360,
                     "floor_friction": 0},
        "contact": {"law": "hooke", "kn": 2e5, "gamma_n": 50, "gamma_t": 25, "mu": 0.5},
        "time": {"dt": DT},
        "neighbor": {"skin": 0.1},
        "packing": {"method": "file", "file": packing},
        "shear": {"angular_velocity": OMEGA, "duration": duration},
        "measure": {"window_start": window[0], "window_end": window[1], "snapshot_every": 2, "slice_lo": 1,
                    "slice_hi": 4.7, "height_slices": [1, 2, 3, 4], "bin_width": 0.5, "fit_lo": 22, "fit_hi": 29.5,
                    "write_snapshots": False},
    }


def profile(folder):
    rows = {}
    with open(os.path.join(folder, "comparison_profiles.csv")) as f:
        head = f.readline().strip().split(",")
        for line in f:
            c = dict(zip(head, map(float, line.strip().split(","))))
            rows[c["r"]] = (c["dem_v"], c["dem_v_uncertainty"], c["dem_samples"])
    return rows


def main():
    a = parse_arguments(__doc__, "couette-small", 150.0, "shear time, tau (the window is its last two thirds)")
    out = a.out
    window = (a.duration / 3.0, a.duration)
    atoms = read_dump(a.packing)
    top = max(t["z"] for t in atoms) + 5.0
    write_data(os.path.join(out, "lammps", "couette.data"), "couette-small settled packing", atoms,
               ((-34, 34), (-34, 34), (-1, top)))
    write_packing_dump(os.path.join(out, "packing.dump"), atoms, ((-34, 34), (-34, 34), (-1, 40)))
    lammps_input = LAMMPS_INPUT.format(dt=DT, r_band=R_BAND, r_frozen=R_FROZEN, period=2 * math.pi / OMEGA,
                                       every=int(round(2.0 / DT)), steps=int(round(a.duration / DT)))
    # sfrdem's clock starts its shear after the settle check of the file packing (a few steps at most).
    runs, wall = run_both(a, sfrdem_scene(os.path.join(out, "packing.dump"), a.duration, window), lammps_input)
    b = {k: json.load(open(os.path.join(d, "comparison.json")))["comparison"] for k, d in runs.items()}
    p = {k: profile(d) for k, d in runs.items()}
    result = {"window": window, "wall_seconds": wall, "half_width": {}, "bins": []}
    for k in runs:
        result["half_width"][k] = {"value": b[k]["half_width_dem"], "uncertainty": b[k]["half_width_dem_uncertainty"],
                                   "plateau": b[k].get("half_width_dem_uncertainty_plateau")}
    within = 0
    for r in sorted(p["sfrdem"]):
        (vs, es, ns), (vl, el, nl) = p["sfrdem"][r], p["lammps"][r]
        z = combined_z(vs, es, vl, el)
        within += abs(z) < 2
        result["bins"].append({"r": r, "sfrdem": vs, "sfrdem_uncertainty": es, "lammps": vl, "lammps_uncertainty": el, "z": z})
    result["bins_within_2_sigma"] = within
    with open(os.path.join(out, "lammps_couette_small.json"), "w") as f:
        json.dump(result, f, indent=2)
    hs, hl = result["half_width"]["sfrdem"], result["half_width"]["lammps"]
    print("couette-small, shear %g tau, window %g..%g tau, fit 22..29.5 d" % (a.duration, *window))
    print("  b sfrdem %.3f +- %.3f d   LAMMPS %.3f +- %.3f d   difference %.1f combined sigma"
          % (number(hs["value"]), number(hs["uncertainty"]), number(hl["value"]), number(hl["uncertainty"]),
             combined_z(hs["value"], hs["uncertainty"], hl["value"], hl["uncertainty"])))
    print("  v/v_w bin by bin: %d of %d bins within 2 combined sigma" % (within, len(result["bins"])))
    print("  wall time: LAMMPS %.0f s on %d ranks, sfrdem %.0f s on %d threads" % (wall["lammps"], a.ranks, wall["sfrdem"], a.threads))
    print("  all numbers: %s" % os.path.join(out, "lammps_couette_small.json"))


if __name__ == "__main__":
    sys.exit(main())
