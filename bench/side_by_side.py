#!/usr/bin/env python3
"""Side-by-side throughput of sfrdem and Debian's LAMMPS on identical input.

For each case this writes the LAMMPS data file and the equivalent sfrdem scene (the generic `box`
scenario), then runs LAMMPS on 1 and 2 MPI ranks and sfrdem on 1 and 2 threads, alternately, a number
of times in the same run, and prints the medians in particle-steps per second, the ratio
sfrdem (2 threads) / best LAMMPS (1 or 2 ranks), bytes and contacts per particle, and a check that
both engines simulated the same thing (final kinetic energy and touching pairs, printed by both).

Cases
  chute   LAMMPS's chute benchmark: data.chute (32,000 spheres), bench/lammps/in.chute
  silo3x  the settled silo packing (silo_settled.dump, 11,000 spheres) tiled 3x along periodic y
          (33,000 spheres, y width 24), walls at x = +-20, closed floor z = 0: bench/lammps/in.silo3x

Timings are each engine's own loop time: LAMMPS's "Loop time" and sfrdem's time inside step()
(manifest results.cost.wall_seconds); neither includes reading the input.

--cpu-paths baseline,avx2,avx512 runs sfrdem once per CPU path of its hot loops (parallel.cpu_path;
default: auto, the widest the CPU has) in the same alternation, and checks that every path ends with
the bits of the first (final kinetic energy and contact count).

Only the Python standard library is used. Example:
  bench/side_by_side.py --sfrdem build-bench/sfrdem --repeats 5
"""
import argparse
import gzip
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TEMPLATES = Path(__file__).resolve().parent / "lammps"
CASES = ("chute", "silo3x")

# Contact law of both cases (LAMMPS normalisation): kn, kt = 2/7 kn, gamma_n, mu; gamma_t per case.
KN, GAMMA_N, MU = 2.0e5, 50.0, 0.5
DT, SKIN = 1.0e-4, 0.1


def default_peers():
    env = os.environ.get("SFRDEM_PEERS")
    if env:
        return Path(env)
    return (REPO.parent / "shared" / "peers").resolve()


def log(message):
    print(message, file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------------------- inputs

def read_lammps_box(path):
    """Box bounds (lo, hi) from the header of a LAMMPS data file."""
    lo, hi = [0.0] * 3, [0.0] * 3
    with open(path) as f:
        for line in f:
            words = line.split()
            for axis, name in enumerate("xyz"):
                if len(words) >= 4 and words[2] == name + "lo" and words[3] == name + "hi":
                    lo[axis], hi[axis] = float(words[0]), float(words[1])
            if words and words[0] == "Atoms":
                break
    return lo, hi


def prepare_chute(peers, work):
    source = peers / "data.chute.gz"
    if not source.exists():
        raise SystemExit(f"side_by_side: {source} not found (give --peers PATH or set SFRDEM_PEERS)")
    data = work / "data.chute"
    with gzip.open(source, "rt") as fin, open(data, "w") as fout:
        shutil.copyfileobj(fin, fout)
    lo, hi = read_lammps_box(data)
    tilt = math.radians(26.0)  # LAMMPS fix gravity 1.0 chute 26.0
    scene = {
        "scenario": "box",
        "box": {"lo": lo, "hi": hi, "periodic": [True, True, False]},
        "particles": {"source": "lammps_data", "file": str(data), "frozen_types": [2]},
        "contact": {"law": "hooke", "kn": KN, "kt": None, "gamma_n": GAMMA_N, "gamma_t": 0.0, "mu": MU},
        "gravity": [math.sin(tilt), 0.0, -math.cos(tilt)],
        "walls": [],
    }
    return data, TEMPLATES / "in.chute", scene


def prepare_silo3x(peers, work, tiles=3):
    source = peers / "silo_settled.dump.gz"
    if not source.exists():
        raise SystemExit(f"side_by_side: {source} not found (give --peers PATH or set SFRDEM_PEERS)")
    with gzip.open(source, "rt") as f:
        lines = f.read().splitlines()
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    b = lines.index(next(l for l in lines if l.startswith("ITEM: BOX BOUNDS")))
    bounds = [tuple(float(v) for v in lines[b + 1 + a].split()[:2]) for a in range(3)]
    header = lines[b + 4].split()[2:]
    col = {name: k for k, name in enumerate(header)}
    rows = [lines[b + 5 + k].split() for k in range(n)]
    width = bounds[1][1] - bounds[1][0]
    lo = [bounds[0][0], bounds[1][0], bounds[2][0]]
    hi = [bounds[0][1], bounds[1][0] + tiles * width, bounds[2][1]]
    density = 6.0 / math.pi  # m = 1 for d = 1, as in the dump (it has no mass column)
    data = work / "data.silo3x"
    atoms, velocities = [], []
    for t in range(tiles):
        for r in rows:
            ident = int(r[col["id"]]) + t * n
            x, y, z = (float(r[col[c]]) for c in ("x", "y", "z"))
            y = bounds[1][0] + (y - bounds[1][0]) % width + t * width
            diameter = 2.0 * float(r[col["radius"]])
            atoms.append(f"{ident} 1 {diameter!r} {density!r} {x!r} {y!r} {z!r}")
            v = [float(r[col[c]]) for c in ("vx", "vy", "vz")]
            velocities.append(f"{ident} {v[0]!r} {v[1]!r} {v[2]!r} 0 0 0")
    with open(data, "w") as f:
        f.write(f"silo_settled.dump tiled {tiles}x along y (bench/side_by_side.py)\n\n")
        f.write(f"{len(atoms)} atoms\n1 atom types\n\n")
        for a, name in enumerate("xyz"):
            f.write(f"{lo[a]!r} {hi[a]!r} {name}lo {name}hi\n")
        f.write("\nAtoms # sphere\n\n")
        f.write("\n".join(atoms))
        f.write("\n\nVelocities\n\n")
        f.write("\n".join(velocities))
        f.write("\n")
    scene = {
        "scenario": "box",
        "box": {"lo": lo, "hi": hi, "periodic": [False, True, False]},
        "particles": {"source": "lammps_data", "file": str(data)},
        # LAMMPS gran/hooke/history 2e5 NULL 50 NULL 0.5 1: kt = 2/7 kn, gamma_t = gamma_n / 2.
        "contact": {"law": "hooke", "kn": KN, "kt": None, "gamma_n": GAMMA_N, "gamma_t": GAMMA_N / 2, "mu": MU},
        "gravity": [0.0, 0.0, -1.0],
        "walls": [
            {"type": "plane", "name": "left", "point": [-20, 0, 0], "normal": [1, 0, 0]},
            {"type": "plane", "name": "right", "point": [20, 0, 0], "normal": [-1, 0, 0]},
            {"type": "plane", "name": "floor", "point": [0, 0, 0], "normal": [0, 0, 1]},
        ],
    }
    return data, TEMPLATES / "in.silo3x", scene


def write_scene(scene, steps, path, cpu_path):
    scene = dict(scene)
    scene["parallel"] = {"cpu_path": cpu_path}
    scene["time"] = {"dt": DT}
    scene["neighbor"] = {"skin": SKIN}
    scene["run"] = {"steps": steps}
    scene["output"] = {"thermo_every": max(steps, 1), "dump_every": 0}
    path.write_text(json.dumps(scene, indent=1) + "\n")


# ------------------------------------------------------------------------------------------- runs

def busy_cpu_seconds():
    """CPU seconds the whole machine has been busy (all processes), from /proc/stat; None elsewhere."""
    try:
        with open("/proc/stat") as f:
            fields = [int(v) for v in f.readline().split()[1:]]
    except OSError:
        return None
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)  # idle + iowait
    return (sum(fields[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def children_cpu_seconds():
    import resource
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def measured(run):
    """Runs run() and adds 'others_cores': the cores other processes kept busy meanwhile, on average."""
    busy0, ours0, t0 = busy_cpu_seconds(), children_cpu_seconds(), time.monotonic()
    result = run()
    busy1, ours1, t1 = busy_cpu_seconds(), children_cpu_seconds(), time.monotonic()
    if busy0 is not None:
        result["others_cores"] = max(0.0, (busy1 - busy0) - (ours1 - ours0)) / max(t1 - t0, 1e-9)
    return result


def wait_until_idle(limit, threshold=0.25):
    """Waits (at most `limit` seconds) for one second in which other processes use < threshold cores."""
    deadline = time.monotonic() + limit
    while True:
        b0 = busy_cpu_seconds()
        time.sleep(1.0)
        b1 = busy_cpu_seconds()
        if b0 is None or b1 - b0 < threshold or time.monotonic() > deadline:
            return


def run_lammps(args, data, template, ranks, steps, work, tag):
    logfile = work / f"log.{tag}.lammps"
    command = [args.lmp, "-in", str(template), "-var", "data", str(data), "-var", "steps", str(steps),
               "-var", "newton", args.newton, "-log", str(logfile), "-screen", "none", "-nocite"]
    if ranks > 1:
        command = args.mpirun.split() + ["-np", str(ranks)] + command
    env = dict(os.environ, OMP_NUM_THREADS="1")
    done = subprocess.run(command, cwd=work, env=env, capture_output=True, text=True, timeout=args.timeout)
    text = logfile.read_text() if logfile.exists() else ""
    if done.returncode != 0 or "Loop time" not in text:
        raise SystemExit(f"side_by_side: LAMMPS failed ({' '.join(command)}):\n{done.stdout[-2000:]}"
                         f"{done.stderr[-2000:]}{text[-2000:]}")
    m = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    seconds, procs, nsteps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    # The last thermo row before the loop summary: step atoms ke erotate ke+erotate 2*touching.
    before = text[:m.start()].splitlines()
    head = max(k for k, line in enumerate(before) if line.split()[:2] == ["Step", "Atoms"])
    rows = [line.split() for line in before[head + 1:] if re.match(r"^\s*\d+\s", line)]
    last = [float(v) for v in rows[-1]]
    mem = re.search(r"Per MPI rank memory allocat\w+ \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes", text)
    return {
        "seconds": seconds,
        "particle_steps_per_second": atoms * nsteps / seconds,
        "particles": atoms,
        "ranks": procs,
        "final_kinetic_energy": last[4],
        "contacts_per_particle": last[5] / atoms,
        "bytes_per_particle": float(mem.group(1)) * 1024 * 1024 * procs / atoms if mem else float("nan"),
    }


def run_sfrdem(args, scene_file, threads, work, tag):
    out = work / f"sfrdem.{tag}"
    command = [str(args.sfrdem), "run", str(scene_file), "--out", str(out), "--threads", str(threads), "--force"]
    done = subprocess.run(command, cwd=work, capture_output=True, text=True, timeout=args.timeout)
    manifest = out / "manifest.json"
    if done.returncode != 0 or not manifest.exists():
        raise SystemExit(f"side_by_side: sfrdem failed ({' '.join(command)}):\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
    r = json.loads(manifest.read_text())["results"]
    cost = r["cost"]
    return {
        "seconds": cost["wall_seconds"],
        "particle_steps_per_second": cost["particle_steps_per_second"],
        "particles": r["particles"],
        "threads": cost["threads"],
        "final_kinetic_energy": r["final_kinetic_energy"],
        "contacts_per_particle": cost["contacts_per_particle"],
        "bytes_per_particle": cost["bytes_per_particle"],
        "rebuild_seconds": cost["rebuild_seconds"],
        "integrate_seconds": cost["integrate_seconds"],
        "force_seconds": cost["force_seconds"],
        "neighbor_rebuilds": cost["neighbor_rebuilds"],
        "cpu_path": json.loads(manifest.read_text()).get("cpu_path", "?"),
    }


def run_configs(cpu_paths, sfrdem_only):
    """(engine, ranks or threads, CPU path) in the order each repeat runs them."""
    configs = []
    for n in (1, 2):
        if not sfrdem_only:
            configs.append(("lammps", n, None))
        configs += [("sfrdem", n, p) for p in cpu_paths]
    return configs


def label(config, cpu_paths):
    engine, n, path = config
    if engine == "lammps":
        return f"LAMMPS {n} rank{'s' if n > 1 else ''}"
    text = f"sfrdem {n} thread{'s' if n > 1 else ''}"
    return text if len(cpu_paths) == 1 else f"{text} {path}"


def summarise(case, steps, runs, tolerance, cpu_paths):
    """Prints one case's table; returns its summary."""
    med = lambda key, values: statistics.median(v[key] for v in values)
    print(f"\n== {case}: {runs[next(iter(runs))][0]['particles']} particles, {steps} steps, "
          f"{len(next(iter(runs.values())))} repeats (M particle-steps/s) ==")
    print(f"{'':25s} {'median':>8s} {'min':>8s} {'max':>8s}  {'bytes/particle':>14s}  {'contacts/particle':>17s}"
          f"  {'final KE':>16s}  {'others':>6s}")
    summary = {"steps": steps, "configs": {}}
    # others: the most cores that other processes kept busy during any of that row's runs (a shared
    # machine: a row above ~0.2 was measured with less than the whole machine).
    for config in runs:
        values = runs[config]
        rates = [v["particle_steps_per_second"] / 1e6 for v in values]
        row = {
            "median_particle_steps_per_second": statistics.median(rates) * 1e6,
            "all_particle_steps_per_second": [r * 1e6 for r in rates],
            "bytes_per_particle": med("bytes_per_particle", values),
            "contacts_per_particle": values[-1]["contacts_per_particle"],
            "final_kinetic_energy": values[-1]["final_kinetic_energy"],
        }
        if config[0] == "sfrdem":
            # rebuild_seconds includes the build at set-up, which is outside the loop time (seconds).
            row["phase_seconds"] = {p: med(p + "_seconds", values) for p in ("rebuild", "integrate", "force")}
            row["phase_seconds"]["step"] = med("seconds", values)
            row["neighbor_rebuilds"] = values[-1]["neighbor_rebuilds"]
        others = [v["others_cores"] for v in values if "others_cores" in v]
        if others:
            row["others_cores_max"] = max(others)
        if config[0] == "sfrdem":
            row["cpu_path"] = values[-1]["cpu_path"]
        summary["configs"][label(config, cpu_paths)] = row
        bytes_note = "" if config[0] == "sfrdem" else " (est.)"
        print(f"{label(config, cpu_paths):25s} {statistics.median(rates):8.2f} {min(rates):8.2f} {max(rates):8.2f}  "
              f"{row['bytes_per_particle']:8.0f}{bytes_note:6s}  {row['contacts_per_particle']:17.4f}"
              f"  {row['final_kinetic_energy']:16.10g}  {max(others) if others else float('nan'):6.2f}")
    c = summary["configs"]
    lammps = [c[k]["median_particle_steps_per_second"] for k in ("LAMMPS 1 rank", "LAMMPS 2 ranks") if k in c]
    for path in cpu_paths:
        one, two = (label(("sfrdem", n, path), cpu_paths) for n in (1, 2))
        if lammps and two in c:
            ratio = c[two]["median_particle_steps_per_second"] / max(lammps)
            summary.setdefault("ratio_sfrdem2_over_best_lammps", {})[path] = ratio
            print(f"ratio {two} / best LAMMPS (1 or 2 ranks): {ratio:.2f}")
        if "LAMMPS 1 rank" in c and one in c:
            serial = c[one]["median_particle_steps_per_second"] / c["LAMMPS 1 rank"]["median_particle_steps_per_second"]
            summary.setdefault("ratio_sfrdem1_over_lammps1", {})[path] = serial
            print(f"ratio {one} / LAMMPS (1 rank): {serial:.2f}")
        for key in (one, two):
            if key in c:
                p = c[key]["phase_seconds"]
                # The box scene steps with run(), which does the first half of each step but the first of
                # a call inside the force pass before it, and counts it there.
                print(f"{key} (medians): {p['step']:.3f} s stepping: first half (outside the force pass) "
                      f"{p['integrate']:.3f} s, force pass {p['force']:.3f} s, rebuilds {p['rebuild']:.3f} s "
                      f"({c[key]['neighbor_rebuilds']} builds, the set-up one included)")
    # Every CPU path must end with the first path's bits.
    first = label(("sfrdem", 1, cpu_paths[0]), cpu_paths)
    for path in cpu_paths[1:]:
        for n in (1, 2):
            key = label(("sfrdem", n, path), cpu_paths)
            if first in c and key in c:
                same = (c[key]["final_kinetic_energy"] == c[first]["final_kinetic_energy"] and
                        c[key]["contacts_per_particle"] == c[first]["contacts_per_particle"])
                summary.setdefault("same_bits_as_" + cpu_paths[0], {})[key] = same
                print(f"{key}: {'the same final kinetic energy and contacts as' if same else 'DIFFERS from'} {first}")
    # Same physics? Both print the final kinetic energy (translation + rotation) and 2 x touching pairs.
    if "LAMMPS 1 rank" in c and first in c:
        ke_l, ke_s = c["LAMMPS 1 rank"]["final_kinetic_energy"], c[first]["final_kinetic_energy"]
        cn_l, cn_s = c["LAMMPS 1 rank"]["contacts_per_particle"], c[first]["contacts_per_particle"]
        rel_ke = abs(ke_s - ke_l) / max(abs(ke_l), 1e-300)
        rel_cn = abs(cn_s - cn_l) / max(abs(cn_l), 1e-300)
        same = rel_ke < tolerance and rel_cn < tolerance
        summary["check"] = {"relative_ke_difference": rel_ke, "relative_contacts_difference": rel_cn, "agree": same}
        print(f"same physics: final KE {ke_s:.10g} (sfrdem) vs {ke_l:.10g} (LAMMPS), relative difference {rel_ke:.2e}; "
              f"contacts/particle {cn_s:.4f} vs {cn_l:.4f} ({rel_cn:.2e}): "
              f"{'agree' if same else 'DIFFER'} (tolerance {tolerance:g})")
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1000, help="time steps per run (default 1000)")
    parser.add_argument("--repeats", type=int, default=5, help="runs of each engine and thread count (default 5)")
    parser.add_argument("--peers", type=Path, default=None,
                        help="folder with data.chute.gz and silo_settled.dump.gz (default: $SFRDEM_PEERS, "
                             "else ../shared/peers beside the repository)")
    parser.add_argument("--sfrdem", type=Path, default=REPO / "build" / "sfrdem", help="sfrdem program (default build/sfrdem)")
    parser.add_argument("--cases", default=",".join(CASES), help=f"comma-separated cases (default {','.join(CASES)})")
    parser.add_argument("--lmp", default="lmp", help="LAMMPS program (default lmp)")
    parser.add_argument("--mpirun", default="mpirun --allow-run-as-root", help="MPI launcher for 2 ranks")
    parser.add_argument("--newton", default="off", choices=("on", "off"),
                        help="LAMMPS newton setting (default off, as LAMMPS's own in.chute)")
    parser.add_argument("--sfrdem-only", action="store_true", help="run sfrdem only (throughput without LAMMPS)")
    parser.add_argument("--cpu-paths", default="auto",
                        help="comma-separated CPU paths of sfrdem's hot loops, each run in turn (default auto)")
    parser.add_argument("--work", type=Path, default=REPO / "results" / "side_by_side",
                        help="folder for inputs, logs and summary.json (default results/side_by_side, git-ignored)")
    parser.add_argument("--tolerance", type=float, default=0.01,
                        help="relative difference allowed in the final KE and contacts/particle (default 0.01)")
    parser.add_argument("--timeout", type=float, default=900, help="seconds allowed per run")
    parser.add_argument("--wait-idle", type=float, default=0, metavar="S",
                        help="before each run, wait up to S seconds for other processes to leave the CPUs idle "
                             "(a shared machine; default 0: do not wait)")
    parser.add_argument("--max-others", type=float, default=0.3, metavar="CORES",
                        help="a run during which other processes kept more than this many cores busy (from "
                             "/proc/stat) is run again after the CPUs are idle (default 0.3)")
    parser.add_argument("--retries", type=int, default=3,
                        help="reruns of a disturbed run; the last one is kept whatever its disturbance (default 3)")
    args = parser.parse_args()

    peers = (args.peers or default_peers()).resolve()
    if not peers.is_dir():
        raise SystemExit(f"side_by_side: peers folder {peers} not found (give --peers PATH or set SFRDEM_PEERS)")
    args.sfrdem = args.sfrdem.resolve()
    if not os.access(args.sfrdem, os.X_OK):
        raise SystemExit(f"side_by_side: {args.sfrdem} is not an executable (build it, or give --sfrdem PATH)")
    if not args.sfrdem_only and not shutil.which(args.lmp):
        raise SystemExit(f"side_by_side: LAMMPS program '{args.lmp}' not found (apt-get install lammps, or --sfrdem-only)")
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    for c in cases:
        if c not in CASES:
            raise SystemExit(f"side_by_side: unknown case '{c}' (choose from {', '.join(CASES)})")
    args.work = args.work.resolve()
    args.work.mkdir(parents=True, exist_ok=True)
    cpu_paths = [p.strip() for p in args.cpu_paths.split(",") if p.strip()]
    configs = run_configs(cpu_paths, args.sfrdem_only)

    summary = {"sfrdem": str(args.sfrdem), "peers": str(peers), "newton": args.newton,
               "started": time.strftime("%Y-%m-%d %H:%M:%S"), "cases": {}}
    for case in cases:
        work = args.work / case
        work.mkdir(parents=True, exist_ok=True)
        data, template, scene = prepare_chute(peers, work) if case == "chute" else prepare_silo3x(peers, work)
        scene_files = {p: work / f"{case}.{p}.json" for p in cpu_paths}
        for p, f in scene_files.items():
            write_scene(scene, args.steps, f, p)
        runs = {c: [] for c in configs}
        for k in range(args.repeats):
            for config in configs:
                engine, n, path = config
                tag = f"{engine}{n}" + (f".{path}" if path else "")
                for attempt in range(args.retries + 1):
                    if args.wait_idle > 0:
                        wait_until_idle(args.wait_idle)
                    if engine == "lammps":
                        r = measured(lambda: run_lammps(args, data, template, n, args.steps, work, tag))
                    else:
                        r = measured(lambda: run_sfrdem(args, scene_files[path], n, work, tag))
                    if r.get("others_cores", 0.0) <= args.max_others or attempt == args.retries:
                        break
                    log(f"{case} repeat {k + 1}/{args.repeats}: {label(config, cpu_paths):16s} discarded: other processes "
                        f"kept {r['others_cores']:.2f} cores busy; waiting for idle CPUs and running it again")
                    wait_until_idle(max(args.wait_idle, 120))
                runs[config].append(r)
                others = f", other processes busy {r['others_cores']:.2f} cores" if "others_cores" in r else ""
                log(f"{case} repeat {k + 1}/{args.repeats}: {label(config, cpu_paths):16s} "
                    f"{r['particle_steps_per_second'] / 1e6:7.2f} M particle-steps/s ({r['seconds']:.2f} s{others})")
        summary["cases"][case] = summarise(case, args.steps, runs, args.tolerance, cpu_paths)
    summary["finished"] = time.strftime("%Y-%m-%d %H:%M:%S")
    (args.work / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print(f"\nsummary: {args.work / 'summary.json'}")


if __name__ == "__main__":
    main()
