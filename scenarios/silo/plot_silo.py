#!/usr/bin/env python3
"""The silo scene's figures (scenarios/silo/silo_reporting.cpp names this script).

usage: plot_silo.py run RUN_FOLDER | campaign CAMPAIGN_FOLDER
run: comparison_profiles.png (v_z(x) at each height with the SFR curve) and comparison_width2.png
(W^2 against z with the SFR line), from the run's comparison_profiles.csv and comparison.json.
campaign: width2.png (W^2 against z for every case, with the SFR lines), from campaign.json."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sfrdem.plotting import label, number, read_rows, save, save_figure  # noqa: E402


def run(folder):
    rows = read_rows(os.path.join(folder, "comparison_profiles.csv"))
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


def campaign_plot(campaign, folder):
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


def campaign(folder):
    campaign_plot(json.load(open(os.path.join(folder, "campaign.json"))), folder)


if __name__ == "__main__":
    {"run": run, "campaign": campaign}[sys.argv[1]](sys.argv[2])
