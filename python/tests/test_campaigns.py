"""Campaign and Run.metrics over a campaign folder laid out as docs/results-folder.md describes it."""

import tempfile
import unittest
from pathlib import Path

from sfrdem import Campaign, MissingFileError, Run

from .synthetic import write_json

COST = {"particle_steps": 3.0e7, "wall_seconds": 1.5, "cpu_seconds": 1.4, "particle_steps_per_second": 2.0e7,
        "bytes_per_particle": 471, "threads": 1, "neighbor_rebuilds": 336}
PACKING = {"particles": 150, "bed_height": 8.5, "bulk_fraction": 0.58, "mean_fraction": 0.57, "settled_at": 9.25}

SILO_RESULTS = {
    "particles": 140, "removed": 10, "simulated_tau": 12.25, "packing": PACKING, "cost": COST,
    "silo": {"flow_rate": {"rate": 5.5, "uncertainty": 3.0, "window": [1, 3]}},
    "comparison": {
        "dem": {"width2_slope": 1.0, "width2_slope_uncertainty": 0.25, "width2_intercept": -0.5,
                "width2_intercept_uncertainty": 0.125},
        "sfr": {"width2_slope": 1.25, "width2_intercept": 0.0, "width2_slope_theory": 1.3,
                "width2_intercept_theory": 0.1},
        "heights": [
            {"z": 10.0, "width2_dem": 3.0, "width2_dem_uncertainty": 0.5, "width2_sfr": 3.5,
             "gaussian_variance_dem": 2.0, "gaussian_variance_dem_uncertainty": 0.25, "gaussian_variance_sfr": 2.5,
             "profile_error": 0.01},
            {"z": 2.5, "width2_dem": None, "width2_dem_uncertainty": None, "width2_sfr": 1.5,
             "gaussian_variance_dem": None, "gaussian_variance_dem_uncertainty": None, "gaussian_variance_sfr": 1.0,
             "profile_error": None},
        ],
    },
}

# What the silo scene makes of those results (scenarios/scene_reporting.hpp run_metrics): the manifest's
# `metrics`, and the case's row of campaign.json.
SILO_METRICS = {
    "width2_slope": {"dem": 1.0, "dem_uncertainty": 0.25, "sfr": 1.25, "theory": 1.3},
    "width2_intercept": {"dem": -0.5, "dem_uncertainty": 0.125, "sfr": 0.0, "theory": 0.1},
    "heights": SILO_RESULTS["comparison"]["heights"],
    "gaussian_variance_at": {"10": {"dem": 2.0, "dem_uncertainty": 0.25, "sfr": 2.5},
                             "2.5": {"dem": None, "dem_uncertainty": None, "sfr": 1.0}},
    "flow_rate": {"rate": 5.5, "uncertainty": 3.0},
    "packing": PACKING,
    "cost": {key: COST[key] for key in ("particle_steps", "wall_seconds", "cpu_seconds", "particle_steps_per_second",
                                        "bytes_per_particle", "threads")},
}


def case_entry(case_id: str, mu: float, status: str) -> dict:
    return {"id": case_id, "parameters": {"contact.mu": mu}, "scene": f"scenes/{case_id}.json",
            "folder": f"cases/{case_id}", "log": f"logs/{case_id}.log", "seed": 1, "packing_from": None,
            "estimated_particle_steps": 1.5e7, "status": status}


class CampaignFolderTest(unittest.TestCase):
    def setUp(self):
        folder = tempfile.TemporaryDirectory(prefix="sfrdem-campaign-")
        self.addCleanup(folder.cleanup)
        self.folder = Path(folder.name)
        # The sweep has finished mu-0.3 and not yet started mu-0.5.
        write_json(self.folder / "campaign_manifest.json", {
            "campaign": "t", "scenario": "silo", "varied": ["contact.mu"], "status": "running",
            "cases": [case_entry("mu-0.3", 0.3, "finished"), case_entry("mu-0.5", 0.5, "pending")]})
        write_json(self.folder / "cases" / "mu-0.3" / "manifest.json", {
            "inputs": {"scenario": "silo", "contact": {"mu": 0.3}}, "status": "finished", "results": SILO_RESULTS,
            "metrics": SILO_METRICS})

    def test_the_case_table_reads_each_case_from_its_own_folder(self):
        campaign = Campaign(self.folder)
        self.assertEqual((campaign.name, campaign.scenario, campaign.varied), ("t", "silo", ["contact.mu"]))
        done, waiting = campaign.cases
        self.assertEqual((done.id, done.parameters, done.status, done.sweep_status),
                         ("mu-0.3", {"contact.mu": 0.3}, "finished", "finished"))
        self.assertEqual(done.folder, self.folder / "cases" / "mu-0.3")
        self.assertEqual(done.metrics, SILO_METRICS)
        # As in campaign.json: a case without a manifest has not started, and has no metrics.
        self.assertEqual((waiting.id, waiting.status, waiting.sweep_status, waiting.metrics),
                         ("mu-0.5", "not started", "pending", None))

    def test_a_case_that_has_not_finished_has_no_metrics(self):
        # An interrupted case's manifest has no results yet: its numbers would be half a run's.
        write_json(self.folder / "cases" / "mu-0.5" / "manifest.json",
                   {"inputs": {"scenario": "silo"}, "status": "interrupted: interrupted at t = 3 tau"})
        waiting = Campaign(self.folder).case("mu-0.5")
        self.assertEqual(waiting.status, "interrupted: interrupted at t = 3 tau")
        self.assertIsNone(waiting.metrics)

    def test_a_case_an_older_build_finished_takes_its_metrics_from_campaign_json(self):
        # A manifest without `metrics` (written before sfrdem kept them there): the case's row of
        # campaign.json once the sweep has written it, and nothing before.
        manifest = self.folder / "cases" / "mu-0.3" / "manifest.json"
        write_json(manifest, {"inputs": {"scenario": "silo"}, "status": "finished", "results": SILO_RESULTS})
        self.assertIsNone(Campaign(self.folder).case("mu-0.3").metrics)
        self.assertIsNone(Run(manifest.parent).metrics)
        write_json(self.folder / "campaign.json", {"cases": [{"id": "mu-0.3", "metrics": SILO_METRICS}]})
        self.assertEqual(Campaign(self.folder).case("mu-0.3").metrics, SILO_METRICS)

    def test_a_run_has_metrics_once_it_has_finished(self):
        self.assertEqual(Run(self.folder / "cases" / "mu-0.3").metrics, SILO_METRICS)
        write_json(self.folder / "cases" / "mu-0.5" / "manifest.json",
                   {"inputs": {"scenario": "silo"}, "status": "running", "metrics": SILO_METRICS})
        self.assertIsNone(Run(self.folder / "cases" / "mu-0.5").metrics)

    def test_each_case_opens_as_a_run(self):
        campaign = Campaign(self.folder)
        run = campaign.run("mu-0.3")
        self.assertIsInstance(run, Run)
        self.assertEqual(run.inputs["contact"]["mu"], 0.3)
        with self.assertRaises(MissingFileError):
            campaign.run("mu-0.5")
        with self.assertRaises(KeyError) as caught:
            campaign.case("mu-0.7")
        self.assertIn("mu-0.3, mu-0.5", str(caught.exception))

    def test_campaign_json_is_missing_until_every_case_has_ended(self):
        with self.assertRaises(MissingFileError) as caught:
            Campaign(self.folder).results
        self.assertIn(str(self.folder / "campaign.json"), str(caught.exception))

    def test_a_folder_without_a_campaign_manifest_is_not_a_campaign(self):
        with self.assertRaises(MissingFileError) as caught:
            Campaign(self.folder / "cases")
        self.assertIn("campaign_manifest.json", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
