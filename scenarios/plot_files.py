"""What the plot scripts share. A figure is saved as every file sfrdem writes is, to NAME.tmp.PID
beside its target and renamed into place, so that a reader never sees half a PNG and a killed plot
leaves only a temporary (which `sfrdem run --resume` removes). The rest reads what the scenes'
scripts plot: result tables, campaign cases and their labels."""

import csv
import os


def save_figure(fig, path, dpi):
    temporary = "%s.tmp.%d" % (path, os.getpid())
    fig.savefig(temporary, dpi=dpi, format=os.path.splitext(path)[1][1:])
    os.replace(temporary, path)


def save(fig, folder, name):
    """Lays out, saves as folder/name (atomically) and closes a figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    save_figure(fig, os.path.join(folder, name), dpi=120)
    plt.close(fig)


def read_table(path):
    """A CSV file as rows of floats keyed by column."""
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def number(x):
    """A JSON number, NaN for null (a value not measured)."""
    return float("nan") if x is None else float(x)


def label(case, varied):
    """A campaign case named by the values of the varied keys ("mu = 0.3"), else by its id."""
    parts = ["%s = %s" % (k.split(".")[-1], case["parameters"][k]) for k in varied if k in case["parameters"]]
    return ", ".join(parts) if parts else case["id"]


def finished(campaign, folder):
    """The finished cases of a campaign with their comparison_profiles.csv rows."""
    out = []
    for case in campaign["cases"]:
        path = os.path.join(folder, case["folder"], "comparison_profiles.csv")
        if case["status"] == "finished" and os.path.exists(path):
            out.append((case, read_table(path)))
    return out
