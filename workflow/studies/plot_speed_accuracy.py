#!/usr/bin/env python3
"""The speed-accuracy chart, from FOLDER/speed_accuracy.json: for each observable, the relative error of
every variant against the reference versus its cost (CPU seconds of the steps, log axes), one marker per variant
coloured by knob, filled where the error exceeds the combined statistical uncertainty and hollow where
it does not (a grey tick marks that uncertainty); and the counted error (the excess beyond it, worst
observable) against cost with the Pareto front. Writes speed_accuracy.png.

usage: plot_speed_accuracy.py FOLDER"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sfrdem.plotting import save_figure  # noqa: E402

folder = sys.argv[1]
study = json.load(open(os.path.join(folder, "speed_accuracy.json")))
observables = study["observables"]
variants = [v for v in study["variants"] if v["finished"] and v["cost"]["cpu_seconds"]]
knobs = sorted({v["knob"] for v in variants})
colours = {k: "C%d" % (i % 10) for i, k in enumerate(knobs)}
k_sigma = study["significance"]
FLOOR = 1e-4  # errors below this (or exactly zero) are drawn here

panels = len(observables) + 1
fig, axes = plt.subplots(1, panels, figsize=(4.6 * panels, 4.6))


def mark(ax, x, y, v, filled):
    c = colours[v["knob"]]
    ax.plot([x], [max(y, FLOOR)], "o", ms=7, mec=c, mfc=c if filled else "white", mew=1.5)
    ax.annotate(v["name"], (x, max(y, FLOOR)), fontsize=6, xytext=(4, 3), textcoords="offset points")


for ax, ob in zip(axes, observables):
    for v in variants:
        o = v["observables"][ob["key"]]
        if v["name"] == study["reference"] or o["relative_error"] is None:
            continue
        x = v["cost"]["cpu_seconds"]
        ref = abs(o["value"] - o["delta"])
        if o["combined_uncertainty"] and ref > 0:
            ax.plot([x], [max(k_sigma * o["combined_uncertainty"] / ref, FLOOR)], "_", color="0.5", ms=12, mew=1.5)
        mark(ax, x, o["relative_error"], v, o["significant"])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cost: CPU seconds (all threads)")
    ax.set_ylabel("|variant - reference| / reference")
    unit = " (%s)" % ob["unit"] if ob["unit"] else ""
    ax.set_title("%s%s" % (ob["label"], unit), fontsize=9)

ax = axes[-1]
front = sorted((v for v in variants if v["on_front"]), key=lambda v: v["cost"]["cpu_seconds"])
for v in variants:
    if v["worst_counted_error"] is None:
        continue
    mark(ax, v["cost"]["cpu_seconds"], v["worst_counted_error"], v, v["worst_counted_error"] > 0)
if front:
    xs, ys = [], []
    for v in front:
        y = max(v["worst_counted_error"], FLOOR)
        if xs:
            xs.append(v["cost"]["cpu_seconds"])
            ys.append(ys[-1])
        xs.append(v["cost"]["cpu_seconds"])
        ys.append(y)
    ax.plot(xs, ys, "-", color="k", lw=1, alpha=0.6, label="Pareto front")
ax.axhline(FLOOR, color="0.7", lw=0.8, ls=":")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("cost: CPU seconds (all threads)")
ax.set_ylabel("counted error (beyond %g sigma), worst observable" % k_sigma)
ax.set_title("error that counts; dotted: within the uncertainty", fontsize=9)
handles = [plt.Line2D([], [], marker="o", ls="", color=colours[k], label=k) for k in knobs]
fig.legend(handles=handles + ([plt.Line2D([], [], color="k", label="Pareto front")] if front else []), fontsize=8,
           frameon=False, loc="lower center", ncol=len(handles) + 1)
fig.suptitle("%s: filled markers are errors beyond %g combined standard errors, hollow ones are within them "
             "(grey tick: that uncertainty)" % (study["study"], k_sigma), fontsize=9)
fig.tight_layout(rect=(0, 0.07, 1, 0.97))
save_figure(fig, os.path.join(folder, "speed_accuracy.png"), dpi=110)
