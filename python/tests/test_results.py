"""Run over a results folder laid out as docs/results-folder.md describes it."""

import tempfile
import unittest
import zlib
from pathlib import Path

import numpy as np

from sfrdem import MalformedFileError, MissingFileError, Run

from .synthetic import sfrdem_dump_text, snapshot_bytes, write_csv, write_json, write_text

INPUTS = {"scenario": "silo", "time": {"dt": 2e-4}, "measure": {"heights": [2, 4]}}


def snapshot(step: int, n: int = 3) -> bytes:
    return snapshot_bytes(step=step, time=step * 2e-4, periodic=(False, True, False), box_lo=(-6, 0, -1e9),
                          box_hi=(6, 3, 1e9), wedge_angle=0.0, wedge_centre=(0, 0, 0), ids=np.arange(n),
                          x=np.full((n, 3), float(step)), group=np.zeros(n, dtype=int))


def dump(step: int, n: int = 3) -> str:
    zeros = np.zeros((n, 3))
    return sfrdem_dump_text(timestep=step, box_lo=(-6, 0, -2), box_hi=(6, 3, 131), periodic=(False, True, False),
                            ids=np.arange(1, n + 1), group=np.zeros(n, dtype=int), x=np.full((n, 3), float(step)),
                            v=zeros, omega=zeros, f=zeros, radius=np.full(n, 0.5))


class RunFolderTest(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-run-")
        self.addCleanup(folder.cleanup)
        self.folder = Path(folder.name)
        write_json(self.folder / "manifest.json", {
            "program": "sfrdem", "inputs": INPUTS, "status": "finished",
            "results": {"particles": 3, "simulated_tau": 14.5}})
        write_csv(self.folder / "thermo.csv", {"time": [0.5, 14.5], "particles": [3, 3]})
        write_json(self.folder / "comparison.json", {"scene": "silo", "dem": {"orifice_opened_at": 12.25}})
        # Frames out of step order on disk, and the temporaries a kill leaves (NAME.tmp.PID).
        for step in (20000, 10000, 100000):
            (self.folder / "snapshots").mkdir(exist_ok=True)
            (self.folder / "snapshots" / f"snapshot.{step:09d}.bin").write_bytes(snapshot(step))
        (self.folder / "snapshots" / "snapshot.000030000.bin.tmp.4242").write_bytes(b"half a file")
        write_text(self.folder / "dump" / "dump.000005000.lammpstrj.gz", dump(5000))
        write_text(self.folder / "dump" / "dump.000000001.lammpstrj", dump(1))
        write_text(self.folder / "dump" / "dump.000010000.lammpstrj.gz.tmp.4242", "half a file")
        packing = dump(61782).encode()
        (self.folder / "packing.dump").write_bytes(packing)
        write_json(self.folder / "packing.json", {"particles": 3, "dump_bytes": len(packing), "dump_crc32": zlib.crc32(packing)})

    def test_the_manifest_gives_inputs_status_and_results(self):
        run = Run(self.folder)
        self.assertEqual(run.inputs, INPUTS)
        self.assertEqual(run.scenario, "silo")
        self.assertEqual(run.status, "finished")
        self.assertTrue(run.finished)
        self.assertEqual(run.results["simulated_tau"], 14.5)

    def test_tables_are_read_by_name(self):
        run = Run(self.folder)
        np.testing.assert_array_equal(run.thermo["time"], [0.5, 14.5])
        self.assertIs(run.table("thermo"), run.thermo, "a table is read once, then kept")
        self.assertEqual(run.comparison["dem"]["orifice_opened_at"], 12.25)

    def test_frames_come_in_step_order_without_the_temporaries(self):
        # Steps have 9 digits in the names, and a kill can leave NAME.tmp.PID beside them: neither
        # the name order nor a stray temporary may decide which frames a script sees.
        run = Run(self.folder)
        self.assertEqual(list(run.snapshot_files()), [10000, 20000, 100000])
        self.assertEqual([frame.step for frame in run.snapshots()], [10000, 20000, 100000])
        self.assertEqual([frame.x[0, 0] for frame in run.snapshots()], [10000.0, 20000.0, 100000.0])
        self.assertEqual(list(run.dump_files()), [1, 5000])
        self.assertEqual([frame.timestep for frame in run.dumps()], [1, 5000])

    def test_a_run_without_frames_has_none(self):
        for name in ("snapshots", "dump"):
            for path in (self.folder / name).iterdir():
                path.unlink()
            (self.folder / name).rmdir()
        run = Run(self.folder)
        self.assertEqual((run.snapshot_files(), run.dump_files()), ({}, {}))

    def test_the_packing_dump_is_checked_against_its_record(self):
        self.assertEqual(Run(self.folder).packing_frame().timestep, 61782)
        path = self.folder / "packing.dump"
        data = bytearray(path.read_bytes())
        data[-2] = ord("7")  # the last radius, 0.5, becomes 0.7: still a dump, but not the one recorded
        path.write_bytes(bytes(data))
        with self.assertRaises(MalformedFileError) as caught:
            Run(self.folder).packing_frame()
        self.assertIn(str(path), str(caught.exception))
        self.assertIn("CRC-32", str(caught.exception))

    def test_a_folder_without_a_manifest_is_not_a_run(self):
        (self.folder / "manifest.json").unlink()
        with self.assertRaises(MissingFileError) as caught:
            Run(self.folder)
        self.assertIn(str(self.folder / "manifest.json"), str(caught.exception))

    def test_a_missing_table_is_named(self):
        with self.assertRaises(MissingFileError) as caught:
            Run(self.folder).width
        self.assertIn(str(self.folder / "width.csv"), str(caught.exception))

    def test_a_damaged_manifest_is_named(self):
        (self.folder / "manifest.json").write_text('{"status": "fini')
        with self.assertRaises(MalformedFileError) as caught:
            Run(self.folder).status
        self.assertIn(str(self.folder / "manifest.json"), str(caught.exception))
        self.assertIn("not valid JSON", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
