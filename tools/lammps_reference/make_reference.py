#!/usr/bin/env python3
"""Makes the LAMMPS force-law reference used by tests/crosscheck: two small configurations of
overlapping, spinning, polydisperse spheres (walls and a frozen group included), run for 50 steps by
Debian's LAMMPS (`lmp`) under gran/hooke/history and gran/hertz/history, with and without tangential
damping. Forces and torques are dumped at steps 0, 1, 10 and 50.

Run from anywhere:  python3 tools/lammps_reference/make_reference.py
It rewrites tests/data/lammps/*.  Needs `lmp` (Debian package lammps) on the PATH."""
import gzip
import math
import os
import random
import shutil
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.normpath(os.path.join(HERE, "..", "..", "tests", "data", "lammps"))
DUMP_STEPS = (0, 1, 10, 50)


def jittered_packing(rng, inside, lo, hi, spacing):
    """Sites of a jittered cubic lattice with polydisperse diameters that overlap a little."""
    atoms = []
    z = lo[2] + 0.45
    while z < hi[2]:
        y = lo[1] + 0.45
        while y < hi[1]:
            x = lo[0] + 0.45
            while x < hi[0]:
                p = (x + rng.uniform(-0.04, 0.04), y + rng.uniform(-0.04, 0.04), z + rng.uniform(-0.04, 0.04))
                if inside(p):
                    atoms.append(p)
                x += spacing
            y += spacing
        z += spacing
    return atoms


def write_data(path, atoms, box, rng):
    with open(path, "w") as f:
        f.write("sfrdem force-law cross-check configuration\n\n")
        f.write(f"{len(atoms)} atoms\n2 atom types\n\n")
        for axis, (a, b) in zip("xyz", box):
            f.write(f"{a} {b} {axis}lo {axis}hi\n")
        f.write("\nAtoms # sphere\n\n")
        rows = []
        for k, p in enumerate(atoms, start=1):
            diameter = rng.uniform(0.88, 1.12)
            atom_type = 2 if p[2] < 0.9 and rng.random() < 0.5 else 1  # some frozen particles at the bottom
            rows.append((k, atom_type, diameter, 6.0 / math.pi, p))
            f.write(f"{k} {atom_type} {diameter:.17g} {6.0 / math.pi:.17g} {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
        f.write("\nVelocities\n\n")
        for k, atom_type, _, _, _ in rows:
            v = [0.0] * 6 if atom_type == 2 else [rng.uniform(-1, 1) for _ in range(3)] + [rng.uniform(-2, 2) for _ in range(3)]
            f.write(f"{k} " + " ".join(f"{c:.17g}" for c in v) + "\n")


def kept_frames(lines):
    """The dump frames at DUMP_STEPS (LAMMPS 20220106 cannot skip frames itself)."""
    frame, keep = [], False
    for line in lines:
        if line.startswith("ITEM: TIMESTEP"):
            if keep:
                yield from frame
            frame, keep = [], None
        frame.append(line)
        if keep is None and len(frame) == 2:
            keep = int(line) in DUMP_STEPS
    if keep:
        yield from frame


def lammps_input(data, dump, law, dampflag, walls, periodic):
    kn, gn = ("200000", "50") if law == "hooke" else ("400000", "100")
    wall_lines = "\n".join(
        f"fix w{k} all wall/gran {law}/history {kn} NULL {gn} NULL 0.4 {dampflag} {w}" for k, w in enumerate(walls))
    return f"""units lj
atom_style sphere
atom_modify map array
boundary {periodic}
newton off
comm_modify vel yes
read_data {data}
group mobile type 1
group frozen type 2
velocity frozen set 0 0 0
pair_style gran/{law}/history {kn} NULL {gn} NULL 0.5 {dampflag}
pair_coeff * *
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
timestep 0.0001
fix grav all gravity 1.0 vector 0 0 -1
{wall_lines}
fix freeze frozen freeze
fix integrate mobile nve/sphere
dump d all custom 1 {dump} id fx fy fz tqx tqy tqz
dump_modify d sort id format float %.17g
thermo 50
run 50
"""


def main():
    if not shutil.which("lmp"):
        raise SystemExit("lmp (Debian package lammps) is not on the PATH")
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(2026)
    scenes = {
        # Periodic in x, plane walls at y = 0 and y = 8, floor at z = 0.
        "box": dict(box=((0, 8), (0, 8), (0, 5)), periodic="p f f",
                    walls=["yplane 0 8", "zplane 0 NULL"],
                    inside=lambda p: True, lo=(0, 0, 0), hi=(7.9, 7.9, 4.6)),
        # A cylinder of radius 4 (touched from inside) on a floor.
        "cylinder": dict(box=((-5, 5), (-5, 5), (0, 5)), periodic="f f f",
                         walls=["zcylinder 4.0", "zplane 0 NULL"],
                         inside=lambda p: math.hypot(p[0], p[1]) < 3.55, lo=(-4, -4, 0), hi=(4, 4, 3.6)),
    }
    work = tempfile.mkdtemp()
    for name, scene in scenes.items():
        atoms = jittered_packing(rng, scene["inside"], scene["lo"], scene["hi"], 1.0)
        data = os.path.join(OUT, f"{name}.data")
        write_data(data, atoms, scene["box"], rng)
        for law in ("hooke", "hertz"):
            for dampflag in (0, 1):
                dump = os.path.join(work, f"{name}_{law}_damp{dampflag}.dump")
                script = os.path.join(work, "in.lmp")
                with open(script, "w") as f:
                    f.write(lammps_input(data, dump, law, dampflag, scene["walls"], scene["periodic"]))
                subprocess.run(["lmp", "-in", script, "-log", "none", "-echo", "none", "-screen", "none"],
                               check=True, cwd=work)
                with open(dump) as src, gzip.open(os.path.join(OUT, os.path.basename(dump) + ".gz"), "wt") as dst:
                    dst.writelines(kept_frames(src))
                print(f"{name}: {len(atoms)} atoms, {law}, dampflag {dampflag}")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
