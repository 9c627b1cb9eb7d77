#!/usr/bin/env python3
"""Plots of one run's DEM-against-SFR comparison, from the run folder's comparison_profiles.csv.

usage: plot_run.py RUN_FOLDER silo|couette
Couette: comparison_log.png (v/v_w on a log scale, DEM with errors, SFR H1 and H2) and
comparison_linear.png. Silo: comparison_profiles.png (v_z(x) at each height with the SFR curve) and
comparison_width2.png (W^2 against z with the SFR line)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from plot_files import save_figure  # noqa: E402


def read_table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def couette(folder):
    rows = read_table(os.path.join(folder, "comparison_profiles.csv"))
    comparison = json.load(open(os.path.join(folder, "comparison.json")))["comparison"]
    lo, hi = comparison["fit_window"]
    r = [x["r"] for x in rows]
    for scale in ("log", "linear"):
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ok = [x for x in rows if x["dem_v"] > 0 or scale == "linear"]
        ax.errorbar([x["r"] for x in ok], [x["dem_v"] for x in ok],
                    yerr=[0 if math.isnan(x["dem_v_uncertainty"]) else x["dem_v_uncertainty"] for x in ok],
                    fmt="o", ms=3, color="k", label="DEM")
        ax.plot(r, [x["sfr_H1_v"] for x in rows], "-", color="tab:blue", label="SFR, H1")
        ax.plot(r, [x["sfr_H2_v"] for x in rows], "--", color="tab:red", label="SFR, H2")
        ax.axvspan(lo, hi, color="0.92", zorder=0, label="fit window")
        ax.set_xlabel("r / d")
        ax.set_ylabel("v / v_w")
        if scale == "log":
            ax.set_yscale("log")
            positive = [x["dem_v"] for x in rows if x["dem_v"] > 0] + [x["sfr_H2_v"] for x in rows if x["sfr_H2_v"] > 0]
            ax.set_ylim(max(min(positive), 1e-6) / 2, 2)
        ax.legend(frameon=False)
        ax.set_title("Couette: DEM b = %.3g d, SFR H1 b = %.3g d" % (
            comparison["half_width_dem"], comparison["sfr"]["half_width"][comparison["fitted_quantity"]]["H1"]))
        fig.tight_layout()
        save_figure(fig, os.path.join(folder, "comparison_%s.png" % scale), dpi=120)
        plt.close(fig)


def silo(folder):
    rows = read_table(os.path.join(folder, "comparison_profiles.csv"))
    comparison = json.load(open(os.path.join(folder, "comparison.json")))["comparison"]
    heights = sorted({x["z"] for x in rows})
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, z in enumerate(heights):
        part = [x for x in rows if x["z"] == z]
        colour = "C%d" % (k % 10)
        ax.plot([x["x"] for x in part], [x["dem_v"] for x in part], "o", ms=3, color=colour, label="DEM z = %g" % z)
        ax.plot([x["x"] for x in part], [x["sfr_v"] for x in part], "-", color=colour)
    ax.set_xlabel("x / d")
    ax.set_ylabel("downward velocity per unit flux (1/d)")
    ax.set_title("Silo: DEM (points) and SFR (lines)")
    ax.legend(frameon=False, fontsize=7, ncol=2)
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, "comparison_profiles.png"), dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    h = comparison["heights"]
    ax.errorbar([x["z"] for x in h], [x["width2_dem"] for x in h],
                yerr=[0 if x["width2_dem_uncertainty"] is None else x["width2_dem_uncertainty"] for x in h],
                fmt="o", color="k", label="DEM")
    ax.plot([x["z"] for x in h], [x["width2_sfr"] for x in h], "-", color="tab:blue",
            label="SFR (slope %.3g d)" % comparison["sfr"]["width2_slope"])
    ax.set_xlabel("z / d")
    ax.set_ylabel("W^2 / d^2")
    ax.legend(frameon=False)
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, "comparison_width2.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    {"couette": couette, "silo": silo}[sys.argv[2]](sys.argv[1])
