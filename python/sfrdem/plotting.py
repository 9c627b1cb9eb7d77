"""What the plot scripts of the scenes and studies share (scenarios/*/plot_*.py,
workflow/studies/plot_*.py). sfrdem runs those scripts with this package on PYTHONPATH (its copy
beside the scripts, share/sfrdem/python), so an installed program plots with no path into the sources.

A figure is saved as every file sfrdem writes is, to NAME.tmp.PID beside its target and renamed into
place, so that a reader never sees half a PNG and a killed plot leaves only a temporary (which
`sfrdem run --resume` removes). matplotlib is imported only where a figure is made: `import sfrdem`
needs numpy alone.
"""

from __future__ import annotations

import math
import os

from .csv_tables import read_csv


def save_figure(fig, path: str, dpi: int) -> None:
    """Writes `fig` to `path` (its format from the extension), atomically."""
    temporary = "%s.tmp.%d" % (path, os.getpid())
    fig.savefig(temporary, dpi=dpi, format=os.path.splitext(path)[1][1:])
    os.replace(temporary, path)


def save(fig, folder: str, name: str) -> None:
    """Lays out, saves as folder/name (atomically) and closes a figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    save_figure(fig, os.path.join(folder, name), dpi=120)
    plt.close(fig)


def read_rows(path: str) -> list[dict[str, float]]:
    """A CSV table as rows of floats keyed by column (read_csv's columns, turned into rows)."""
    columns = read_csv(path)
    count = len(next(iter(columns.values()))) if columns else 0
    return [{name: float(values[k]) for name, values in columns.items()} for k in range(count)]


def number(x) -> float:
    """A JSON number, NaN for null (a value not measured)."""
    return math.nan if x is None else float(x)


def label(case: dict, varied: list[str]) -> str:
    """A campaign case named by the values of the varied keys ("mu = 0.3"), else by its id."""
    parts = ["%s = %s" % (k.split(".")[-1], case["parameters"][k]) for k in varied if k in case["parameters"]]
    return ", ".join(parts) if parts else case["id"]


def finished(campaign: dict, folder: str) -> list[tuple[dict, list[dict[str, float]]]]:
    """The finished cases of a campaign (its campaign.json) with their comparison_profiles.csv rows."""
    out = []
    for case in campaign["cases"]:
        path = os.path.join(folder, case["folder"], "comparison_profiles.csv")
        if case["status"] == "finished" and os.path.exists(path):
            out.append((case, read_rows(path)))
    return out
