"""A campaign folder of `sfrdem sweep`: the plan, every case's state and results, each case's run.

The folder (docs/results-folder.md, "A campaign folder") holds campaign_manifest.json (the plan and
the sweep's record of every case), cases/<id>/ (each exactly a run folder), scenes/<id>.json and,
once every case has ended, campaign.json and report.md. Each case's true state is its own
cases/<id>/manifest.json; the case table here reads it, as campaign.json does, so it is current
while the sweep is still going.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from .errors import MissingFileError
from .json_files import read_json, required
from .results import Run


@dataclass(frozen=True)
class Case:
    """One case of a campaign, as a row of campaign.json's `cases`, with the sweep's own record."""

    id: str
    parameters: dict[str, Any]  # the dotted scene keys the case sets, with their values
    status: str  # the case's own manifest status; 'not started' when it has none
    sweep_status: str  # campaign_manifest.json's: pending, running, finished, failed: ..., blocked: ...
    folder: Path  # cases/<id>/, absolute
    packing_from: str | None  # the id of the case whose packing.dump it starts from
    # The headline numbers campaign.json gives a finished case: its manifest's `metrics` (Run.metrics),
    # else, for a case a build older than that key finished, campaign.json's row; None otherwise.
    metrics: dict[str, Any] | None

    @property
    def finished(self) -> bool:
        return self.status == "finished"


class Campaign:
    """The campaign folder `folder`, which must hold campaign_manifest.json."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self._manifest_path = self.folder / "campaign_manifest.json"
        if not self._manifest_path.is_file():
            raise MissingFileError(self._manifest_path, "no campaign_manifest.json: not an sfrdem campaign folder")

    def __repr__(self) -> str:
        return f"Campaign({str(self.folder)!r})"

    @cached_property
    def manifest(self) -> dict[str, Any]:
        """campaign_manifest.json: the campaign, its cases as the sweep recorded them, the estimate."""
        return read_json(self._manifest_path)

    @property
    def name(self) -> str:
        return required(self.manifest, "campaign", self._manifest_path)

    @property
    def scenario(self) -> str:
        return required(self.manifest, "scenario", self._manifest_path)

    @property
    def status(self) -> str:
        """The sweep's state: running, finished, failed: ..., interrupted: ..., emitted for Slurm."""
        return required(self.manifest, "status", self._manifest_path)

    @property
    def varied(self) -> list[str]:
        """Every scene key some case sets, in the order first met."""
        return required(self.manifest, "varied", self._manifest_path)

    @cached_property
    def results(self) -> dict[str, Any]:
        """campaign.json, written when every case has ended (MissingFileError before)."""
        return read_json(self.folder / "campaign.json")

    @cached_property
    def cases(self) -> list[Case]:
        """Every case in the campaign's order, each with its state read from its own folder."""
        return [self._case(entry) for entry in required(self.manifest, "cases", self._manifest_path)]

    def case(self, case_id: str) -> Case:
        """The case `case_id`; KeyError naming the campaign's ids when there is no such case."""
        for case in self.cases:
            if case.id == case_id:
                return case
        raise KeyError(f"{self.folder}: no case '{case_id}'; the cases are {', '.join(c.id for c in self.cases)}")

    def run(self, case_id: str) -> Run:
        """The results folder of the case `case_id` (MissingFileError when it has not started)."""
        return Run(self.case(case_id).folder)

    def _case(self, entry: dict[str, Any]) -> Case:
        folder = self.folder / required(entry, "folder", self._manifest_path)
        manifest_path = folder / "manifest.json"
        manifest = read_json(manifest_path) if manifest_path.is_file() else None
        status = required(manifest, "status", manifest_path) if manifest is not None else "not started"
        case_id = required(entry, "id", self._manifest_path)
        return Case(
            id=case_id,
            parameters=entry.get("parameters") or {},
            status=status,
            sweep_status=entry.get("status", "pending"),
            folder=folder,
            packing_from=entry.get("packing_from"),
            metrics=self._metrics(case_id, manifest) if status == "finished" else None,
        )

    def _metrics(self, case_id: str, manifest: dict[str, Any]) -> dict[str, Any] | None:
        if "metrics" in manifest:
            return manifest["metrics"]
        if not (self.folder / "campaign.json").is_file():
            return None
        rows = [row for row in self.results.get("cases", []) if row.get("id") == case_id]
        return rows[0].get("metrics") if rows else None
