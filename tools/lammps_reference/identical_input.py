"""What the identical-input checks against Debian's LAMMPS share (couette_small.py, silo_small.py):
reading the peers' settled packings, writing them for both engines, running a program with its output
to a log, and comparing two measured values by their combined error."""
import argparse
import gzip
import json
import math
import os
import subprocess
import time


def read_dump(path):
    """The atoms of a LAMMPS text dump (plain or .gz) as dicts of its columns."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = f.read().split("\n")
    i = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[i + 1])
    k = next(j for j, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    return [dict(zip(cols, map(float, lines[k + 1 + a].split()))) for a in range(n)]


def write_data(path, title, atoms, box):
    """A LAMMPS data file (atom_style sphere, density 6/pi) of the atoms in box ((xlo, xhi), ...)."""
    with open(path, "w") as f:
        f.write("%s\n\n%d atoms\n1 atom types\n\n" % (title, len(atoms)))
        for (lo, hi), axis in zip(box, "xyz"):
            f.write("%.6f %.6f %slo %shi\n" % (lo, hi, axis, axis))
        f.write("\nAtoms # sphere\n\n")
        for a in atoms:
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (a["id"], 2 * a["radius"], 6 / math.pi, a["x"], a["y"], a["z"]))
        f.write("\nVelocities\n\n")
        for a in atoms:
            f.write("%d %.17g %.17g %.17g 0 0 0\n" % (a["id"], a.get("vx", 0), a.get("vy", 0), a.get("vz", 0)))


def write_packing_dump(path, atoms, box, periodic="ff ff ff"):
    """The packing as sfrdem reads it: a plain-text LAMMPS dump with the columns it needs."""
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS %s\n" % (len(atoms), periodic))
        for lo, hi in box:
            f.write("%.17g %.17g\n" % (lo, hi))
        f.write("ITEM: ATOMS id type x y z vx vy vz radius\n")
        for t in atoms:
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n" % (t["id"], t["x"], t["y"], t["z"], t.get("vx", 0),
                                                                       t.get("vy", 0), t.get("vz", 0), t["radius"]))


def run(cmd, cwd=None, log=None):
    """Runs cmd (raising if it fails) with its output to log; returns its wall time in seconds."""
    t = time.time()
    with open(log, "w") if log else open(os.devnull, "w") as out:
        subprocess.run(cmd, cwd=cwd, check=True, stdout=out, stderr=subprocess.STDOUT)
    return time.time() - t


def lammps_command(lmp, ranks):
    return ["mpirun", "--allow-run-as-root", "-np", str(ranks), lmp] if ranks > 1 else [lmp]


def parse_arguments(description, scene, default_duration, duration_help):
    """The options every check takes; out and sfrdem made absolute, out/lammps/frames created."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--packing", required=True, help="the settled %s packing, a LAMMPS text dump" % scene)
    ap.add_argument("--sfrdem", default="build/sfrdem")
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--out", default="results/lammps-" + scene)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--duration", type=float, default=default_duration, help=duration_help)
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    a.sfrdem = os.path.abspath(a.sfrdem)
    os.makedirs(os.path.join(a.out, "lammps", "frames"), exist_ok=True)
    return a


def run_both(a, scene, lammps_input):
    """Writes the sfrdem scene and the LAMMPS input, runs LAMMPS, sfrdem, and `sfrdem measure` on
    LAMMPS's frames (from t = 0). Returns the two measured folders and the engines' wall times."""
    scene_file = os.path.join(a.out, "scene.json")
    with open(scene_file, "w") as f:
        json.dump(scene, f, indent=2)
    with open(os.path.join(a.out, "lammps", "in.lammps"), "w") as f:
        f.write(lammps_input)
    t_lammps = run(lammps_command(a.lmp, a.ranks) + ["-in", "in.lammps", "-log", "log.lammps"],
                   cwd=os.path.join(a.out, "lammps"), log=os.path.join(a.out, "lammps", "stdout.txt"))
    folders = {"sfrdem": os.path.join(a.out, "sfrdem"), "lammps": os.path.join(a.out, "lammps-measured")}
    t_sfrdem = run([a.sfrdem, "run", scene_file, "--out", folders["sfrdem"], "--force", "--threads", str(a.threads)],
                   log=os.path.join(a.out, "sfrdem.log"))
    run([a.sfrdem, "measure", scene_file, "--frames", os.path.join(a.out, "lammps", "frames"), "--start", "0",
         "--out", folders["lammps"], "--force"], log=os.path.join(a.out, "measure.log"))
    return folders, {"lammps": t_lammps, "sfrdem": t_sfrdem}


def number(x):
    return float("nan") if x is None else x


def combined_z(a, ea, b, eb):
    """(a - b) over the combined error, nan where an error is missing."""
    a, ea, b, eb = map(number, (a, ea, b, eb))
    return (a - b) / math.hypot(ea, eb) if ea > 0 and eb > 0 else float("nan")
