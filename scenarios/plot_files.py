"""What the plot scripts share: a figure is saved as every file sfrdem writes is, to NAME.tmp.PID
beside its target and renamed into place, so that a reader never sees half a PNG and a killed plot
leaves only a temporary (which `sfrdem run --resume` removes)."""

import os


def save_figure(fig, path, dpi):
    temporary = "%s.tmp.%d" % (path, os.getpid())
    fig.savefig(temporary, dpi=dpi, format=os.path.splitext(path)[1][1:])
    os.replace(temporary, path)

