"""What the identical-input checks against Debian's LAMMPS share (couette_small.py, silo_small.py):
reading the peers' settled packings, writing them for both engines, running a program with its output
to a log, and comparing two measured values by their combined error."""
import gzip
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


def number(x):
    return float("nan") if x is None else x


def combined_z(a, ea, b, eb):
    """(a - b) over the combined error, nan where an error is missing."""
    a, ea, b, eb = map(number, (a, ea, b, eb))
    return (a - b) / math.hypot(ea, eb) if ea > 0 and eb > 0 else float("nan")
