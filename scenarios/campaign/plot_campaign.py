#!/usr/bin/env python3
"""Figures of a whole campaign, from its campaign.json and its cases' comparison_profiles.csv.

usage: plot_campaign.py CAMPAIGN_FOLDER
Couette: profiles_log.png and profiles_linear.png (v/v_w of every case, DEM with errors, SFR H1
dashed, one SFR curve per distinct cell); half_width_friction.png for a friction sweep (DEM b against
mu_c, with the SFR values of its reference table); collapse.png for a shear-rate sweep (omega/omega_w
of every rate, semi-log); radius_comparison.png for a radius sweep (each cell with its SFR H1 and H2).
Silo: width2.png (W^2 against z for every case, with the SFR lines)."""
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
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def number(x):
    return float("nan") if x is None else float(x)


def label(case, varied):
    parts = ["%s = %s" % (k.split(".")[-1], case["parameters"][k]) for k in varied if k in case["parameters"]]
    return ", ".join(parts) if parts else case["id"]


def finished(campaign, folder):
    out = []
    for case in campaign["cases"]:
        path = os.path.join(folder, case["folder"], "comparison_profiles.csv")
        if case["status"] == "finished" and os.path.exists(path):
            out.append((case, read_table(path)))
    return out


def save(fig, folder, name):
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, name), dpi=120)
    plt.close(fig)


def couette_profiles(campaign, folder, cases):
    varied = campaign["varied"]
    for scale in ("log", "linear"):
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        cells = []
        for k, (case, rows) in enumerate(cases):
            colour = "C%d" % (k % 10)
            ok = [x for x in rows if x["dem_v"] > 0 or scale == "linear"]
            ax.errorbar([x["r"] for x in ok], [x["dem_v"] for x in ok],
                        yerr=[0 if math.isnan(x["dem_v_uncertainty"]) else x["dem_v_uncertainty"] for x in ok],
                        fmt="o", ms=3, color=colour, label="DEM " + label(case, varied))
            cell = (case["metrics"]["cell"]["inner_radius"], case["metrics"]["cell"]["outer_radius"])
            if cell not in cells:
                style = ("--", ":", "-.")[len(cells) % 3]
                cells.append(cell)
                ax.plot([x["r"] for x in rows], [x["sfr_H1_v"] for x in rows], style, color="k",
                        label="SFR H1, r_in = %g d, r_out = %g d" % cell)
        ax.set_xlabel("r / d")
        ax.set_ylabel("v / v_w")
        if scale == "log":
            ax.set_yscale("log")
            positive = [x["dem_v"] for _, rows in cases for x in rows if x["dem_v"] > 0]
            if positive:
                ax.set_ylim(max(min(positive), 1e-6) / 2, 2)
        ax.legend(frameon=False, fontsize=7)
        ax.set_title("%s: velocity profiles" % campaign["campaign"])
        save(fig, folder, "profiles_%s.png" % scale)


def friction_plot(campaign, folder):
    cases = [c for c in campaign["cases"] if c["status"] == "finished"]
    if not cases:
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    mu = [number(c["metrics"]["cell"]["mu"]) for c in cases]
    b = [number(c["metrics"]["half_width_dem"]) for c in cases]
    err = [number(c["metrics"]["half_width_dem_uncertainty"]) for c in cases]
    ax.errorbar(mu, b, yerr=[0 if math.isnan(e) else e for e in err], fmt="o", color="k", label="DEM")
    # The SFR does not depend on mu_c: one band per spot size, spanning phi = 20..30 deg (H1).
    for n, cell in enumerate(campaign.get("sfr_reference", [])):
        for Ls, colour in ((3.0, "tab:blue"), (4.0, "tab:red")):
            values = [r["H1"] for r in cell["rows"] if r["Ls"] == Ls and r["H1"] is not None]
            if values:
                ax.axhspan(min(values), max(values), color=colour, alpha=0.25,
                           label="SFR H1, Ls = %g d, phi = 20-30 deg%s" % (
                               Ls, "" if n == 0 else ", r_in = %g d" % cell["inner_radius"]))
    ax.set_xlabel("contact friction mu_c")
    ax.set_ylabel("half-width b / d")
    ax.legend(frameon=False, fontsize=7)
    ax.set_title("%s: half-width against friction" % campaign["campaign"])
    save(fig, folder, "half_width_friction.png")


def collapse_plot(campaign, folder, cases):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (case, rows) in enumerate(cases):
        ok = [x for x in rows if x["dem_omega"] > 0]
        ax.plot([x["r"] for x in ok], [x["dem_omega"] for x in ok], "o-", ms=3, color="C%d" % (k % 10),
                label=label(case, campaign["varied"]))
    ax.set_yscale("log")
    ax.set_xlabel("r / d")
    ax.set_ylabel("omega / omega_w")
    ax.legend(frameon=False, fontsize=7)
    ax.set_title("%s: normalised angular velocity" % campaign["campaign"])
    save(fig, folder, "collapse.png")


def radius_plot(campaign, folder, cases):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (case, rows) in enumerate(cases):
        colour = "C%d" % (k % 10)
        ok = [x for x in rows if x["dem_v"] > 0]
        ax.plot([x["r"] for x in ok], [x["dem_v"] for x in ok], "o", ms=3, color=colour,
                label="DEM " + label(case, campaign["varied"]))
        ax.plot([x["r"] for x in rows], [x["sfr_H1_v"] for x in rows], "-", color=colour, label="SFR H1")
        ax.plot([x["r"] for x in rows], [x["sfr_H2_v"] for x in rows], ":", color=colour, label="SFR H2")
    ax.set_yscale("log")
    ax.set_xlabel("r / d")
    ax.set_ylabel("v / v_w")
    ax.legend(frameon=False, fontsize=7)
    ax.set_title("%s: DEM against SFR" % campaign["campaign"])
    save(fig, folder, "radius_comparison.png")


def silo_plot(campaign, folder):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    cases = [c for c in campaign["cases"] if c["status"] == "finished"]
    for k, case in enumerate(cases):
        colour = "C%d" % (k % 10)
        h = case["metrics"]["heights"]
        ax.errorbar([x["z"] for x in h], [number(x["width2_dem"]) for x in h],
                    yerr=[0 if x["width2_dem_uncertainty"] is None else x["width2_dem_uncertainty"] for x in h],
                    fmt="o", color=colour, label="DEM " + label(case, campaign["varied"]))
        ax.plot([x["z"] for x in h], [number(x["width2_sfr"]) for x in h], "-", color=colour, label="SFR")
    ax.set_xlabel("z / d")
    ax.set_ylabel("W^2 / d^2")
    ax.legend(frameon=False, fontsize=7)
    ax.set_title("%s: mean-square width against height" % campaign["campaign"])
    save(fig, folder, "width2.png")


def main():
    folder = sys.argv[1]
    campaign = json.load(open(os.path.join(folder, "campaign.json")))
    studies = campaign.get("studies", [])
    if campaign["scenario"] == "couette":
        cases = finished(campaign, folder)
        if not cases:
            return
        couette_profiles(campaign, folder, cases)
        if "friction" in studies:
            friction_plot(campaign, folder)
        if "shear_rate" in studies:
            collapse_plot(campaign, folder, cases)
        if "radius" in studies:
            radius_plot(campaign, folder, cases)
    elif campaign["scenario"] == "silo":
        silo_plot(campaign, folder)


if __name__ == "__main__":
    main()
