#!/usr/bin/env python3
"""The silo half of the identical-input check of docs/validation.md: Debian's LAMMPS and sfrdem drain
the same settled packing (silo-small of the peer scenes: 11,000 spheres between plane walls at
x = +-20 d, periodic in y with width 8 d, on a floor z = 0 with a slot orifice |x| < 3 d whose edges
are real edges; Hooke with history 2e5 NULL 50 NULL 0.5 1 for pairs, walls and floor, dt 1e-4 tau;
particles below z = -5 d are deleted). The slot opens at t = 0 and both drains are measured by the same
code over the same window: sfrdem measures its own frames in situ, LAMMPS's dumps go through
`sfrdem measure`. The script prints and writes the flow rate, W^2 at each height with its line, and
the Gaussian variances, each with its blocked-jackknife error.

    python3 tools/lammps_reference/silo_small.py --packing PATH/silo_settled.dump.gz \\
        [--sfrdem build/sfrdem] [--out results/lammps-silo-small] [--ranks 2] [--threads 2] [--duration 60]

LAMMPS has no slotted plane: its floor is two blocks (`fix wall/gran/region` on regions x < -3 and
x > 3 below z = 0, outside them), whose top faces and edges are the floor and the slot's edges. Needs
`lmp` and `mpirun` (Debian packages lammps, openmpi-bin)."""
import json
import os
import sys

from identical_input import combined_z, parse_arguments, read_dump, run_both, write_data, write_packing_dump

HALF_WIDTH, DEPTH, ORIFICE, DELETE_BELOW = 20.0, 8.0, 3.0, -5.0
DT = 1e-4
HEIGHTS = [10.0, 20.0]
WIDTH_HEIGHTS = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]

LAMMPS_INPUT = """units lj
atom_style sphere
boundary f p f
newton off
comm_modify vel yes
read_data silo.data
pair_style gran/hooke/history 200000 NULL 50 NULL 0.5 1
pair_coeff * *
timestep {dt}
neighbor 0.1 bin
neigh_modify delay 0
fix gravity all gravity 1.0 vector 0 0 -1
fix side_walls all wall/gran hooke/history 200000 NULL 50 NULL 0.5 1 xplane -{w} {w}
region floor_left block -{w2} -{a} INF INF -3 0 side out units box
region floor_right block {a} {w2} INF INF -3 0 side out units box
fix floor_left all wall/gran/region hooke/history 200000 NULL 50 NULL 0.5 1 region floor_left
fix floor_right all wall/gran/region hooke/history 200000 NULL 50 NULL 0.5 1 region floor_right
fix integrate all nve/sphere
region below block INF INF INF INF INF {below} units box
fix drain all evaporate 100 100000 below 4287
dump frames all custom {every} frames/dump.*.txt id x y z
thermo 10000
run {steps}
"""


def sfrdem_scene(packing, duration, window):
    return {
        "scenario": "silo",
        "geometry": {"half_width": HALF_WIDTH, "depth": DEPTH, "orifice_half_width": ORIFICE, "wall_friction": 0.5},
        "particles": {"count": 11000},
        "contact": {"law": "hooke", "kn": 2e5, "gamma_n": 50, "gamma_t": 25, "mu": 0.5},
        "time": {"dt": DT},
        "neighbor": {"skin": 0.1},
        "packing": {"method": "file", "file": packing},
        "drain": {"friction": 0.5, "duration": duration, "delete_below": DELETE_BELOW},
        "measure": {"window_start": window[0], "window_end": window[1], "snapshot_every": 1, "heights": HEIGHTS,
                    "width_heights": WIDTH_HEIGHTS, "write_snapshots": False},
    }


def measured(folder):
    results = json.load(open(os.path.join(folder, "manifest.json")))["results"]
    silo, comparison = results["silo"], results["comparison"]
    out = {"flow_rate": (silo["flow_rate"]["rate"], silo["flow_rate"]["uncertainty"]),
           "width2_slope": (comparison["dem"]["width2_slope"], comparison["dem"]["width2_slope_uncertainty"]),
           "width2_intercept": (comparison["dem"]["width2_intercept"], comparison["dem"]["width2_intercept_uncertainty"])}
    for h in comparison["heights"]:
        out["width2 z=%g" % h["z"]] = (h["width2_dem"], h["width2_dem_uncertainty"])
        if h.get("gaussian_variance_dem") is not None:
            out["gaussian variance z=%g" % h["z"]] = (h["gaussian_variance_dem"], h["gaussian_variance_dem_uncertainty"])
    return out


def main():
    a = parse_arguments(__doc__, "silo-small", 60.0, "drain time, tau (the window is its last two thirds)")
    out = a.out
    window = (a.duration / 3.0, a.duration)
    atoms = read_dump(a.packing)
    top = max(t["z"] for t in atoms) + 5.0
    write_data(os.path.join(out, "lammps", "silo.data"), "silo-small settled packing", atoms,
               ((-HALF_WIDTH, HALF_WIDTH), (0.0, DEPTH), (DELETE_BELOW - 5.0, top)))
    write_packing_dump(os.path.join(out, "packing.dump"), atoms, ((-HALF_WIDTH, HALF_WIDTH), (0.0, DEPTH), (-8.0, top)),
                       periodic="ff pp ff")
    lammps_input = LAMMPS_INPUT.format(dt=DT, w=HALF_WIDTH, w2=HALF_WIDTH + 5.0, a=ORIFICE, below=DELETE_BELOW,
                                       every=int(round(1.0 / DT)), steps=int(round(a.duration / DT)))
    folders, wall = run_both(a, sfrdem_scene(os.path.join(out, "packing.dump"), a.duration, window), lammps_input)
    m = {k: measured(d) for k, d in folders.items()}
    result = {"window": window, "wall_seconds": wall, "observables": []}
    print("silo-small drain, %g tau, window %g..%g tau after the slot opens" % (a.duration, *window))
    for key, (vs, es) in m["sfrdem"].items():
        vl, el = m["lammps"].get(key, (None, None))
        z = combined_z(vs, es, vl, el)
        result["observables"].append({"observable": key, "sfrdem": vs, "sfrdem_uncertainty": es, "lammps": vl,
                                      "lammps_uncertainty": el, "z": z})
        print("  %-24s sfrdem %10.4f +- %8.4f   LAMMPS %10.4f +- %8.4f   %+5.1f combined sigma"
              % (key, vs, es, vl if vl is not None else float("nan"), el if el is not None else float("nan"), z))
    with open(os.path.join(out, "lammps_silo_small.json"), "w") as f:
        json.dump(result, f, indent=2)
    print("  wall time: LAMMPS %.0f s on %d ranks, sfrdem %.0f s on %d threads" % (wall["lammps"], a.ranks, wall["sfrdem"], a.threads))
    print("  all numbers: %s" % os.path.join(out, "lammps_silo_small.json"))


if __name__ == "__main__":
    sys.exit(main())
