#!/usr/bin/env python3
"""The Couette scene's figures (scenarios/couette/couette_reporting.cpp names this script).

usage: plot_couette.py run RUN_FOLDER | campaign CAMPAIGN_FOLDER
run: comparison_log.png (v/v_w on a log scale, DEM with errors, SFR H1 and H2) and
comparison_linear.png, from the run's comparison_profiles.csv and comparison.json.
campaign: profiles_log.png and profiles_linear.png (v/v_w of every case, DEM with errors, SFR H1
dashed, one SFR curve per distinct cell); half_width_friction.png for a friction sweep (DEM b against
mu_c, with the SFR values of its reference table); collapse.png for a shear-rate sweep (omega/omega_w
of every rate, semi-log); radius_comparison.png for a radius sweep (each cell with its SFR H1 and H2),
from campaign.json and the cases' comparison_profiles.csv."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sfrdem.plotting import finished, label, number, read_rows, save, save_figure  # noqa: E402


def run(folder):
    rows = read_rows(os.path.join(folder, "comparison_profiles.csv"))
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


def campaign(folder):
    results = json.load(open(os.path.join(folder, "campaign.json")))
    studies = results.get("studies", [])
    cases = finished(results, folder)
    if not cases:
        return
    couette_profiles(results, folder, cases)
    if "friction" in studies:
        friction_plot(results, folder)
    if "shear_rate" in studies:
        collapse_plot(results, folder, cases)
    if "radius" in studies:
        radius_plot(results, folder, cases)


if __name__ == "__main__":
    {"run": run, "campaign": campaign}[sys.argv[1]](sys.argv[2])
