"""Read what sfrdem writes: run folders, campaign folders, snapshots, LAMMPS dumps and tables.

Standard library and numpy only. Every file is described in docs/results-folder.md; a file that is
missing raises MissingFileError (a FileNotFoundError), one that is damaged or foreign raises
MalformedFileError (a ValueError), both naming the file.

    import sfrdem

    run = sfrdem.Run("results/silo")                   # a folder of `sfrdem run`
    print(run.status, run.results["simulated_tau"])     # manifest.json
    print(run.metrics["cost"]["particle_steps"])        # its headline numbers, as campaign.json's
    thermo = run.thermo                                 # {column: float64 array}
    print(thermo["time"][-1], thermo["particles"][-1])
    for frame in run.snapshots():                       # snapshots/*.bin, in step order
        print(frame.step, frame.time, len(frame), frame.x.mean(axis=0))
    campaign = sfrdem.Campaign("results/friction-sweep")
    for case in campaign.cases:                         # id, parameters, status, metrics
        print(case.id, case.parameters, case.status)
"""

from .campaigns import Campaign, Case
from .csv_tables import read_csv
from .dumps import DumpFrame, read_dump
from .errors import MalformedFileError, MissingFileError
from .json_files import read_json
from .results import Run
from .snapshots import GROUP_NAMES, Snapshot, read_snapshot

__all__ = [
    "Campaign",
    "Case",
    "DumpFrame",
    "GROUP_NAMES",
    "MalformedFileError",
    "MissingFileError",
    "Run",
    "Snapshot",
    "read_csv",
    "read_dump",
    "read_json",
    "read_snapshot",
]
