"""The package against the files the real program writes: set SFRDEM_BINARY to the sfrdem program.

    SFRDEM_BINARY=build/sfrdem /usr/bin/python3 -m unittest discover -s python/tests -t python

A tiny silo (about 4 s), a campaign of two tinier ones (about 3 s), and campaigns of two tiny Couette
cells (about 6 s) and two boxes are run once each, on one thread, without plots (SFRDEM_SCRIPTS
pointing nowhere).
"""

import json
import os
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy as np

from sfrdem import Campaign, Run

BINARY = os.environ.get("SFRDEM_BINARY")
NEEDS_BINARY = unittest.skipUnless(BINARY, "set SFRDEM_BINARY to the sfrdem program to run it")

SILO_SCENE = {
    "scenario": "silo", "time": {"dt": 2e-4},
    "geometry": {"half_width": 6, "depth": 3, "orifice_half_width": 1.5},
    "particles": {"count": 400},
    "packing": {"method": "generate", "generate": {"fraction": 0.34}, "settle_ke": 1e-4},
    "drain": {"duration": 2},
    "measure": {"window_start": 1, "window_end": 2, "blocks": 2, "snapshot_every": 0.5, "heights": [2, 4],
                "width_heights": [2, 3]},
    "output": {"dump_every": 1, "compress": True},
}

# tests/support/scene_fixtures.hpp quick_silo(): 150 particles, a case in about a second.
QUICK_SILO = {
    "scenario": "silo", "time": {"dt": 2e-4},
    "geometry": {"half_width": 5, "depth": 3, "orifice_half_width": 1.5},
    "particles": {"count": 150},
    "packing": {"method": "generate", "generate": {"fraction": 0.34}, "settle_ke": 1e-4},
    "drain": {"duration": 3},
    "measure": {"window_start": 1, "window_end": 3, "blocks": 2, "snapshot_every": 0.5, "heights": [1.5, 3],
                "width_heights": [1, 2, 3], "write_snapshots": False},
    "output": {"checkpoint_every": 1, "thermo_every": 0.5},
}

# tests/support/scene_fixtures.hpp tiny_couette(), sheared 1 tau: about 600 particles, 3 s a case.
TINY_COUETTE = {
    "scenario": "couette", "time": {"dt": 2e-4},
    "geometry": {"container_radius": 17, "inner_radius": 10, "outer_radius": 15, "band_thickness": 2,
                 "frozen_thickness": 2, "wedge_angle": 60},
    "particles": {"count": 4600},
    "packing": {"method": "generate", "settle_ke": 1e-4},
    "shear": {"angular_velocity": 0.1, "duration": 1},
    "measure": {"window_start": 0, "window_end": 1, "snapshot_every": 0.25, "slice_lo": 1, "slice_hi": 3.5,
                "height_slices": [1, 2], "fit_lo": 11, "fit_hi": 14, "write_snapshots": False},
    "output": {"checkpoint_every": 0},
}

# A box of spheres on a floor: a scene that reports only its results and cost.
TINY_BOX = {
    "scenario": "box",
    "box": {"lo": [0, 0, 0], "hi": [6, 6, 10], "periodic": [True, True, False]},
    "particles": {"source": "lattice", "lattice": {"lo": [0, 0, 0], "hi": [6, 6, 4], "spacing": 1.0}},
    "walls": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]}],
    "run": {"steps": 200},
}


def sfrdem(folder: Path, *arguments: str) -> None:
    """Run the program in `folder`, without plots; fail the test with its output if it fails."""
    environment = dict(os.environ, SFRDEM_SCRIPTS="/nonexistent")
    done = subprocess.run([BINARY, *arguments], cwd=folder, env=environment, capture_output=True, text=True,
                          timeout=120)
    if done.returncode != 0:
        raise AssertionError(f"sfrdem {' '.join(arguments)} exited with {done.returncode}:\n{done.stdout}{done.stderr}")


class ProgramTest(unittest.TestCase):
    """A class whose setUpClass makes a scratch folder, removed at the end."""

    @classmethod
    def make_folder(cls) -> Path:
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-program-")
        cls.addClassCleanup(folder.cleanup)
        return Path(folder.name)


@NEEDS_BINARY
class SiloRunTest(ProgramTest):
    @classmethod
    def setUpClass(cls):
        folder = cls.make_folder()
        (folder / "scene.json").write_text(json.dumps(SILO_SCENE))
        sfrdem(folder, "run", "scene.json", "--out", "out", "--threads", "1")
        cls.run_folder = Run(folder / "out")

    def test_the_run_finished(self):
        self.assertEqual(self.run_folder.status, "finished")

    def test_the_finished_run_keeps_its_metrics_in_its_manifest(self):
        # What a campaign table would give this run: the silo's comparison, with the run's cost.
        metrics = self.run_folder.metrics
        self.assertIsInstance(metrics["width2_slope"]["dem"], float)
        # The profile heights (2, 4) and the width heights (2, 3) together.
        self.assertEqual([h["z"] for h in metrics["heights"]], [2.0, 3.0, 4.0])
        self.assertEqual(metrics["cost"]["particle_steps"], self.run_folder.results["cost"]["particle_steps"])
        self.assertEqual(metrics["packing"], self.run_folder.results["packing"])

    def test_the_last_thermo_row_is_the_final_clock(self):
        # A closing thermo row is written at the final time, with 17 digits: the very double of the
        # manifest's simulated_tau, so equal, not close.
        run = self.run_folder
        self.assertEqual(run.thermo["time"][-1], run.results["simulated_tau"])
        self.assertEqual(run.thermo["removed"][-1], run.results["removed"])

    def test_the_last_snapshot_holds_the_particles_left_at_the_end(self):
        run = self.run_folder
        self.assertGreaterEqual(len(run.snapshot_files()), 4, "2 tau of drain, a frame every 0.5 tau")
        last = list(run.snapshots())[-1]
        self.assertEqual(len(last), run.results["particles"])
        self.assertEqual(len(np.unique(last.id)), len(last), "each particle once")

    def test_the_profiles_are_at_the_heights_asked_for(self):
        run = self.run_folder
        self.assertEqual(sorted(set(run.profiles["z"])), run.inputs["measure"]["heights"])
        self.assertEqual(run.width["z"].tolist(), run.inputs["measure"]["width_heights"])

    def test_the_manifest_repeats_the_comparison(self):
        # docs/results-folder.md: comparison.json's `dem` is "also the manifest's results.silo", and
        # its `comparison` block the manifest's results.comparison.
        run = self.run_folder
        self.assertEqual(run.comparison["dem"], run.results["silo"])
        self.assertEqual(run.comparison["comparison"], run.results["comparison"])

    def test_dumps_and_snapshots_hold_the_same_particles_at_the_same_state(self):
        # Two readers of two formats must agree on the same particles. Dumps (dump/ every tau, and
        # packing.dump when the packing settles) and snapshots (every 0.5 tau of the drain) are
        # matched by step; the closest pair is compared. Dumps carry 17 significant digits, exact for
        # a double, so at the same step the positions must be equal. This scene's closest pair is
        # packing.dump and the first snapshot, one step apart; then each particle has moved by at
        # most dt (2|v| + |a| dt) per axis (any second-order integrator, v full- or half-step),
        # with v and a = f/m from the dump (m = (2r)³: density 6/pi).
        run = self.run_folder
        dumps = {frame.timestep: frame for frame in run.dumps()}
        packing = run.packing_frame()
        dumps[packing.timestep] = packing
        snapshots = run.snapshot_files()
        gap, dump_step, snapshot_step = min((abs(d - s), d, s) for d in dumps for s in snapshots)
        self.assertLessEqual(gap, 1, f"no dump within a step of a snapshot: dumps {sorted(dumps)}, snapshots {list(snapshots)}")
        dump = dumps[dump_step]
        snapshot = next(f for f in run.snapshots() if f.step == snapshot_step)

        in_dump, in_snapshot = np.argsort(dump["id"]), np.argsort(snapshot.id)
        np.testing.assert_array_equal(dump["id"][in_dump], snapshot.id[in_snapshot].astype(np.int64))
        np.testing.assert_array_equal(dump["type"][in_dump], snapshot.group[in_snapshot] + 1)
        moved = snapshot.x[in_snapshot] - dump.positions()[in_dump]
        period = np.subtract(snapshot.box_hi, snapshot.box_lo)
        for axis in np.flatnonzero(snapshot.periodic):  # positions are wrapped into the box at rebuilds
            moved[:, axis] -= period[axis] * np.round(moved[:, axis] / period[axis])

        dt = run.inputs["time"]["dt"]
        v = np.column_stack([dump["vx"], dump["vy"], dump["vz"]])[in_dump]
        a = np.column_stack([dump["fx"], dump["fy"], dump["fz"]])[in_dump] / (2 * dump["radius"][in_dump, None]) ** 3
        allowed = gap * (dt * (2 * np.abs(v) + np.abs(a) * gap * dt) + 1e-12)
        self.assertTrue((np.abs(moved) <= allowed).all(),
                        f"steps {dump_step} and {snapshot_step}: largest excess {np.max(np.abs(moved) - allowed):.3g}")

    def test_every_dump_is_a_whole_frame_of_the_scene_box(self):
        run = self.run_folder
        steps = list(run.dump_files())
        self.assertGreaterEqual(len(steps), 14, "a dump every tau over more than 14 tau")
        for step, frame in zip(steps, run.dumps()):
            self.assertEqual(frame.timestep, step, "the name carries the frame's step")
            self.assertEqual(frame.periodic, (False, True, False), "the silo is periodic in y only")
            self.assertEqual((frame.box_lo[0], frame.box_hi[0]), (-6.0, 6.0), "x = +-W")


@NEEDS_BINARY
class CampaignTest(ProgramTest):
    @classmethod
    def setUpClass(cls):
        folder = cls.make_folder()
        campaign = {"campaign": "two-frictions", "description": "two cases", "base": QUICK_SILO,
                    "vary": {"contact.mu": [0.3, 0.5]}}
        (folder / "camp.json").write_text(json.dumps(campaign))
        # --throughput skips the 2 s calibration of the cost estimate, which only the plan uses.
        sfrdem(folder, "sweep", "camp.json", "--out", "out", "--jobs", "1", "--threads", "1", "--throughput", "1e7")
        cls.campaign = Campaign(folder / "out")

    def test_both_cases_finished_with_their_parameters(self):
        self.assertEqual(self.campaign.status, "finished")
        self.assertEqual([(c.id, c.parameters, c.status) for c in self.campaign.cases],
                         [("mu-0.3", {"contact.mu": 0.3}, "finished"), ("mu-0.5", {"contact.mu": 0.5}, "finished")])

    def test_each_case_ran_the_friction_it_is_listed_with(self):
        for case in self.campaign.cases:
            self.assertEqual(self.campaign.run(case.id).inputs["contact"]["mu"], case.parameters["contact.mu"])

    def test_the_case_metrics_are_those_of_campaign_json(self):
        # campaign.json is written once every case has ended; each case's manifest holds the same
        # numbers from the moment it finished.
        written = {entry["id"]: entry for entry in self.campaign.results["cases"]}
        for case in self.campaign.cases:
            # The run's own record, not campaign.json's row that Case.metrics falls back to.
            self.assertEqual(Run(case.folder).metrics, written[case.id]["metrics"])
            self.assertEqual(case.metrics, written[case.id]["metrics"])
            self.assertEqual(case.folder, self.campaign.folder / written[case.id]["folder"])
            self.assertEqual(case.packing_from, written[case.id]["packing_from"])



@NEEDS_BINARY
class OtherScenesCampaignTest(ProgramTest):
    """For the Couette and the box too, the metrics each case's run kept in its manifest when it finished
    must be those the sweep gathered into campaign.json."""

    @classmethod
    def setUpClass(cls):
        folder = cls.make_folder()
        cls.campaigns = {}
        for name, base, vary in (("couette", TINY_COUETTE, {"seed": [1, 2]}), ("box", TINY_BOX, {"run.steps": [100, 200]})):
            campaign = {"campaign": name, "base": base, "vary": vary}
            (folder / f"{name}.json").write_text(json.dumps(campaign))
            sfrdem(folder, "sweep", f"{name}.json", "--out", name, "--jobs", "1", "--threads", "1", "--throughput", "1e7")
            cls.campaigns[name] = Campaign(folder / name)

    def test_the_case_metrics_are_those_of_campaign_json(self):
        for name, campaign in self.campaigns.items():
            written = {entry["id"]: entry for entry in campaign.results["cases"]}
            for case in campaign.cases:
                with self.subTest(scene=name, case=case.id):
                    self.assertEqual(case.status, "finished")
                    self.assertEqual(Run(case.folder).metrics, written[case.id]["metrics"])
                    self.assertEqual(case.metrics, written[case.id]["metrics"])

    def test_the_couette_cases_measured_a_half_width_and_the_box_cases_their_cost(self):
        for case in self.campaigns["couette"].cases:
            self.assertGreater(case.metrics["half_width_dem"], 0)
        for case in self.campaigns["box"].cases:
            steps = case.parameters["run.steps"]
            self.assertEqual(case.metrics["cost"]["particle_steps"], steps * case.metrics["particles"])


if __name__ == "__main__":
    unittest.main()
