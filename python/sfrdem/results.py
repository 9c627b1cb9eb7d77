"""One results folder of `sfrdem run` (also a campaign's cases/<id>/), read lazily.

The folder's files are described in docs/results-folder.md: manifest.json (what ran, its status and
headline results), thermo.csv and the measurement CSVs, comparison.json, packing.json and
packing.dump, snapshots/snapshot.<step>.bin and dump/dump.<step>.lammpstrj[.gz]. A `Run` reads a
file the first time it is asked for and keeps it, so it shows the folder as it was then: make a new
`Run` to follow a run that is still going.
"""

from __future__ import annotations

import re
import zlib
from functools import cached_property
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from .csv_tables import read_csv
from .dumps import DumpFrame, read_dump
from .errors import MalformedFileError, MissingFileError, missing_as_error
from .json_files import read_json, required
from .snapshots import Snapshot, read_snapshot

# The names sfrdem gives its frames; a temporary NAME.tmp.PID left by a kill does not match.
SNAPSHOT_NAME = re.compile(r"snapshot\.(\d+)\.bin")
DUMP_NAME = re.compile(r"dump\.(\d+)\.lammpstrj(\.gz)?")


class Run:
    """The results folder `folder`, which must hold the manifest.json every run writes first."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        if not (self.folder / "manifest.json").is_file():
            raise MissingFileError(self.folder / "manifest.json", "no manifest.json: not an sfrdem results folder")
        self._tables: dict[str, dict[str, np.ndarray]] = {}

    def __repr__(self) -> str:
        return f"Run({str(self.folder)!r})"

    # manifest.json

    @cached_property
    def manifest(self) -> dict[str, Any]:
        """manifest.json: program, version, inputs, status, results, ..."""
        return read_json(self.folder / "manifest.json")

    @property
    def inputs(self) -> dict[str, Any]:
        """The scene with every default resolved: exactly what ran."""
        return required(self.manifest, "inputs", self.folder / "manifest.json")

    @property
    def scenario(self) -> str:
        """The scene type: 'silo', 'couette' or 'box'."""
        return required(self.inputs, "scenario", self.folder / "manifest.json")

    @property
    def status(self) -> str:
        """'running', 'finished', 'interrupted: ...' or 'failed: ...'."""
        return required(self.manifest, "status", self.folder / "manifest.json")

    @property
    def finished(self) -> bool:
        return self.status == "finished"

    @property
    def results(self) -> dict[str, Any] | None:
        """The manifest's `results` (particles, simulated_tau, cost, ...), None until they are in."""
        return self.manifest.get("results")

    @property
    def metrics(self) -> dict[str, Any] | None:
        """The run's headline numbers with their errors, as campaign.json gives them per case.

        The scene works them out when the run finishes and keeps them in the manifest's `metrics`
        (docs/results-folder.md); None for a run that has not finished, or that a build older than
        the metrics key finished.
        """
        return self.manifest.get("metrics") if self.finished else None

    # The CSV tables, as {column: float64 array}

    def table(self, name: str) -> dict[str, np.ndarray]:
        """The table `name`.csv of the folder ('thermo', 'profiles', 'width', ...)."""
        if name not in self._tables:
            self._tables[name] = read_csv(self.folder / f"{name}.csv")
        return self._tables[name]

    @property
    def thermo(self) -> dict[str, np.ndarray]:
        return self.table("thermo")

    @property
    def profiles(self) -> dict[str, np.ndarray]:
        return self.table("profiles")

    @property
    def comparison_profiles(self) -> dict[str, np.ndarray]:
        return self.table("comparison_profiles")

    @property
    def width(self) -> dict[str, np.ndarray]:
        """Silo: W²(z) at `measure.width_heights`."""
        return self.table("width")

    @property
    def flow_rate(self) -> dict[str, np.ndarray]:
        """Silo: the discharge record, one row every 0.5 tau of the drain."""
        return self.table("flow_rate")

    @property
    def half_width_history(self) -> dict[str, np.ndarray]:
        """Couette: b in consecutive blocks of the shear."""
        return self.table("half_width_history")

    # The JSON files of the measurement and the packing

    @cached_property
    def comparison(self) -> dict[str, Any]:
        """comparison.json: scene, inputs, comparison (DEM against SFR) and dem."""
        return read_json(self.folder / "comparison.json")

    @cached_property
    def packing(self) -> dict[str, Any]:
        """packing.json: how the settled packing was made and what it is."""
        return read_json(self.folder / "packing.json")

    def packing_frame(self) -> DumpFrame:
        """The settled packing of packing.dump, checked first against packing.json's size and CRC-32.

        sfrdem refuses a packing dump that does not match its record; so does this, with a
        MalformedFileError naming the dump.
        """
        path = self.folder / "packing.dump"
        with missing_as_error(path):
            data = path.read_bytes()
        expected_bytes, expected_crc = self.packing.get("dump_bytes"), self.packing.get("dump_crc32")
        if expected_bytes is not None and len(data) != expected_bytes:
            raise MalformedFileError(path, f"has {len(data)} bytes; packing.json records {expected_bytes}")
        if expected_crc is not None and zlib.crc32(data) != expected_crc:
            raise MalformedFileError(path, f"fails its CRC-32 (packing.json records {expected_crc}, the file gives {zlib.crc32(data)})")
        return read_dump(path)[0]

    # The frames

    def snapshot_files(self) -> dict[int, Path]:
        """{step: path} of snapshots/, by step; empty when the run kept no snapshots."""
        return _frames_by_step(self.folder / "snapshots", SNAPSHOT_NAME)

    def snapshots(self) -> Iterator[Snapshot]:
        """The snapshot frames in step order, each read when it is reached."""
        return (read_snapshot(path) for path in self.snapshot_files().values())

    def dump_files(self) -> dict[int, Path]:
        """{step: path} of dump/, by step; empty when the run wrote no dumps."""
        return _frames_by_step(self.folder / "dump", DUMP_NAME)

    def dumps(self) -> Iterator[DumpFrame]:
        """The dump frames in step order, each file read when it is reached."""
        return (frame for path in self.dump_files().values() for frame in read_dump(path))


def _frames_by_step(folder: Path, name: re.Pattern) -> dict[int, Path]:
    """The files of `folder` whose whole name matches `name`, keyed and sorted by their step."""
    if not folder.is_dir():
        return {}
    found = {int(match[1]): path for path in folder.iterdir() if (match := name.fullmatch(path.name))}
    return dict(sorted(found.items()))
