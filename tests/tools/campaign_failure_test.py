"""Failed runs and status counts on a tiny real campaign: a run swarmsim refuses
(exit 2) is reported with its log path and does not stop the others; status
counts done/failed/to do; campaign.json records the resolved spec. A bad key or
value is refused before anything is written."""

import json
import re
import unittest

from campaign_testlib import (WANDER_PROPERTIES, CampaignTestCase, campaign, completed_run_dirs,
                              run_json, write_spec)

ITERATIONS = 200
SMALL_SWARM = {"gInitialNumberOfRobots": "20"}


def wander_copy(speed: str = "1.0", data_dir=None) -> str:
    """config/wander.properties with its data paths made absolute (into DATA_DIR, by default
    the project's data/) and the given speed."""
    data_dir = data_dir or WANDER_PROPERTIES.parent.parent / "data"
    text = WANDER_PROPERTIES.read_text().replace("../data/", f"{data_dir}/")
    assert "gWanderSpeed = 1.0" in text
    return text.replace("gWanderSpeed = 1.0", f"gWanderSpeed = {speed}")


class FailedRunTest(CampaignTestCase):
    def setUp(self):
        super().setUp()
        # an experiment whose runs swarmsim refuses when they start (its arena image is not
        # there; the campaign's check of every key and value before it starts passes it)
        self.broken = self.folder / "broken.properties"
        self.broken.write_text(wander_copy(data_dir=self.folder / "no-data"))
        self.spec = write_spec(self.folder, [WANDER_PROPERTIES, self.broken], [1, 2], ITERATIONS,
                               SMALL_SWARM)
        self.campaign_dir = self.folder / "campaign"

    # the bad runs fail with exit 1 overall, the good ones complete, the log paths are given
    def test_failure_is_reported_and_others_complete(self):
        result = campaign("run", self.spec, "--jobs", "2")
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual([d.name for d in completed_run_dirs(self.campaign_dir)], ["seed-1", "seed-2"])
        self.assertTrue(all(d.parent.name == "wander" for d in completed_run_dirs(self.campaign_dir)))
        self.assertIn("2 run(s) complete, 2 failed", result.stderr)
        for seed in (1, 2):
            match = re.search(rf"failed: broken seed {seed}: swarmsim exited with code 2[^\n]*; log: (\S+)",
                              result.stderr)
            self.assertIsNotNone(match, result.stderr)
            log = match.group(1)
            self.assertTrue(log.endswith(("log.txt", ".output.txt")), log)
            with open(log) as log_file:
                self.assertIn("gEnvironmentImageFilename", log_file.read())

        # status: counts and the failed runs with their logs
        status = campaign("status", self.spec)
        self.assertEqual(status.returncode, 0, status.stderr)
        self.assertRegex(status.stdout, r"done\s+2\n\s+running\s+0\n\s+failed\s+2\n\s+to do\s+0")
        self.assertIn("failed runs:", status.stdout)
        self.assertEqual(status.stdout.count("log: "), 2)
        counts = json.loads(campaign("status", self.spec, "--json").stdout)
        self.assertEqual([counts[k] for k in ("total", "done", "running", "failed", "to do")],
                         [4, 2, 0, 2, 0])
        self.assertEqual(sorted(f["seed"] for f in counts["failed_runs"]), [1, 2])

        # a rerun tries the failed runs again and leaves the complete ones alone
        rerun = campaign("run", self.spec, "--jobs", "2")
        self.assertEqual(rerun.returncode, 1)
        self.assertIn("2 complete, 2 to run", rerun.stderr)

        # fixed (none of its runs is complete), the rerun completes them
        self.broken.write_text(wander_copy())
        fixed = campaign("run", self.spec, "--jobs", "2")
        self.assertEqual(fixed.returncode, 0, fixed.stderr)
        self.assertEqual(len(completed_run_dirs(self.campaign_dir)), 4)
        self.assertFalse(list((self.campaign_dir / ".runner").rglob("*.failure.json")))

        # changed again, now that its runs are complete, the folder is refused
        self.broken.write_text(wander_copy(speed="0.5"))
        refused = campaign("run", self.spec)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("experiment broken: properties file changed", refused.stderr)

    # a key or value swarmsim would refuse is one error before anything is written
    def test_bad_value_is_refused_before_any_run(self):
        self.broken.write_text(wander_copy(speed="fast"))
        result = campaign("run", self.spec, "--jobs", "2")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("campaign: experiment broken: swarmsim: ", result.stderr)
        self.assertIn("key 'gWanderSpeed': value 'fast' is not a finite real number", result.stderr)
        self.assertFalse(self.campaign_dir.exists())

    # the manifest lists the resolved spec and every run dir
    def test_manifest(self):
        result = campaign("run", write_spec(self.folder, [WANDER_PROPERTIES], [3, 4], ITERATIONS,
                                            SMALL_SWARM))
        self.assertEqual(result.returncode, 0, result.stderr)
        manifest = json.loads((self.campaign_dir / "campaign.json").read_text())
        self.assertEqual(manifest["iterations"], ITERATIONS)
        self.assertEqual(manifest["seeds"], [3, 4])
        self.assertEqual([e["name"] for e in manifest["experiments"]], ["wander"])
        self.assertEqual([r["run_dir"] for r in manifest["runs"]], ["wander/seed-3", "wander/seed-4"])
        for run in manifest["runs"]:
            document = run_json(self.campaign_dir / run["run_dir"])
            self.assertEqual((document["status"], document["seed"], document["iterations"]),
                             ("complete", run["seed"], ITERATIONS))
        # the same folder with other settings is refused with exit 2
        other = write_spec(self.folder, [WANDER_PROPERTIES], [3, 4], ITERATIONS + 1, SMALL_SWARM,
                           name="other", campaign_dir="campaign")
        refused = campaign("run", other)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("iterations 200 then, 201 now", refused.stderr)


if __name__ == "__main__":
    unittest.main()
