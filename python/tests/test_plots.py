"""The plot scripts on what the real program writes: a silo run, a Couette run and a Couette friction
campaign, each run with its plots (the scripts and the package's sfrdem.plotting found beside the
program, as a user's are), must leave every figure its report embeds, as a real PNG, and no
plots.log (which only a failed script leaves).

    SFRDEM_BINARY=build/sfrdem /usr/bin/python3 -m unittest discover -s python/tests -t python

Needs matplotlib (Debian python3-matplotlib, which tools/setup.sh installs); skipped without it.
"""

import importlib.util
import json
import os
import re
import subprocess
import tempfile
import unittest
from pathlib import Path

from .test_program import BINARY, QUICK_SILO, TINY_COUETTE

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
HAS_MATPLOTLIB = importlib.util.find_spec("matplotlib") is not None


def sfrdem_with_plots(folder: Path, *arguments: str) -> str:
    """Run the program in `folder` with its plots; its output, or the test fails with it."""
    environment = {key: value for key, value in os.environ.items() if key not in ("SFRDEM_SCRIPTS", "PYTHONPATH")}
    # No user site-packages (where tools/setup.sh points at the sources): the scripts must find the
    # package where the program puts it, its copy beside them.
    environment["PYTHONNOUSERSITE"] = "1"
    done = subprocess.run([BINARY, *arguments], cwd=folder, env=environment, capture_output=True, text=True,
                          timeout=300)
    if done.returncode != 0:
        raise AssertionError(f"sfrdem {' '.join(arguments)} exited with {done.returncode}:\n{done.stdout}{done.stderr}")
    return done.stdout + done.stderr


@unittest.skipUnless(BINARY and HAS_MATPLOTLIB, "needs SFRDEM_BINARY and matplotlib")
class PlotScriptsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scratch = tempfile.TemporaryDirectory(prefix="sfrdem-plots-")
        cls.addClassCleanup(scratch.cleanup)
        cls.folder = Path(scratch.name)
        silo = dict(QUICK_SILO, measure=dict(QUICK_SILO["measure"], write_snapshots=True))
        (cls.folder / "silo.json").write_text(json.dumps(silo))
        (cls.folder / "couette.json").write_text(json.dumps(TINY_COUETTE))
        (cls.folder / "friction.json").write_text(json.dumps(
            {"campaign": "friction", "base": TINY_COUETTE, "vary": {"contact.mu": [0.3, 0.5]}}))
        cls.output = {
            "silo": sfrdem_with_plots(cls.folder, "run", "silo.json", "--out", "silo", "--threads", "1"),
            "couette": sfrdem_with_plots(cls.folder, "run", "couette.json", "--out", "couette", "--threads", "1"),
            "friction": sfrdem_with_plots(cls.folder, "sweep", "friction.json", "--out", "friction", "--jobs", "1",
                                          "--threads", "1", "--throughput", "1e7"),
        }

    def assert_figures(self, name: str, expected: list[str]) -> None:
        folder = self.folder / name
        report = (folder / "report.md").read_text()
        embedded = re.findall(r"!\[[^]]*\]\(([^)]+\.png)\)", report)
        self.assertNotIn("plots skipped", self.output[name])
        self.assertFalse((folder / "plots.log").exists(), "a plot script failed")
        for figure in expected:
            self.assertIn(figure, embedded, f"{name}/report.md does not embed {figure}")
        for figure in embedded:
            data = (folder / figure).read_bytes()
            self.assertEqual(data[:8], PNG_MAGIC, f"{name}/{figure} is not a PNG")
            self.assertGreater(len(data), 5000, f"{name}/{figure} is too small to hold a chart")

    def test_a_silo_run_draws_its_profiles_and_widths(self):
        self.assert_figures("silo", ["comparison_profiles.png", "comparison_width2.png"])

    def test_a_couette_run_draws_its_profiles(self):
        self.assert_figures("couette", ["comparison_log.png", "comparison_linear.png"])

    def test_a_friction_campaign_draws_its_trend_and_every_case(self):
        self.assert_figures("friction", ["half_width_friction.png", "profiles_log.png", "profiles_linear.png"])


if __name__ == "__main__":
    unittest.main()
