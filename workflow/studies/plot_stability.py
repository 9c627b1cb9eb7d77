#!/usr/bin/env python3
"""The stability map's chart, from FOLDER/stability.csv: energy error and largest overlap against
dt/t_c for every integrator and contact law, failures marked with crosses. Writes stability.png.

usage: plot_stability.py FOLDER"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sfrdem.plotting import save_figure  # noqa: E402

folder = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(folder, "stability.csv"))))
tests = ["collision", "packing_at_rest", "sheared_flow"]
labels = {"collision": "two-body collision: |1 - E_after/E_before| (undamped)",
          "packing_at_rest": "packing at rest: KE per particle after 1 tau (m g d)",
          "sheared_flow": "flow down an incline: |KE/KE(finest) - 1|"}
fig, axes = plt.subplots(2, 3, figsize=(14, 7.5))
methods = sorted({(r["law"], r["integrator"]) for r in rows})
styles = {m: ("C%d" % k, "os^v"[k % 4]) for k, m in enumerate(methods)}
for col, test in enumerate(tests):
    for method in methods:
        colour, marker = styles[method]
        part = [r for r in rows if r["test"] == test and (r["law"], r["integrator"]) == method]
        for row_index, key in enumerate(("energy_error", "max_overlap")):
            ax = axes[row_index][col]
            ok = [r for r in part if r["failed"] == "0" and r[key] not in ("", "nan") and float(r[key]) > 0]
            bad = [r for r in part if r["failed"] == "1"]
            ax.plot([float(r["dt_over_tc"]) for r in ok], [float(r[key]) for r in ok], marker=marker, color=colour,
                    label="%s, %s" % method, ms=4)
            for r in bad:
                ax.axvline(float(r["dt_over_tc"]), color=colour, alpha=0.25, lw=1)
            if bad:
                first = min(float(r["dt_over_tc"]) for r in bad)
                ax.plot([first], [ax.get_ylim()[1] if ok else 1], "x", color=colour, ms=9, mew=2)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("dt / t_c")
    axes[0][col].set_title(labels[test], fontsize=9)
    axes[0][col].set_ylabel("energy measure")
    axes[1][col].set_ylabel("largest overlap / d")
axes[0][0].legend(fontsize=7, frameon=False)
fig.suptitle("Stability map: crosses and faint lines mark the steps at which the health check stopped the run "
             "or the result was unphysical", fontsize=10)
fig.tight_layout()
save_figure(fig, os.path.join(folder, "stability.png"), dpi=110)
