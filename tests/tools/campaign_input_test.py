"""Bad campaign input gives one line and exit 2 with nothing written, and status tells a run
whose swarmsim died (a failure note beside a run.json still "running") as failed."""

import json
import unittest

from campaign_testlib import WANDER_PROPERTIES, CampaignTestCase, campaign, write_spec

SMALL_SWARM = {"gInitialNumberOfRobots": "10"}


class CampaignInputTest(CampaignTestCase):
    def test_a_misspelled_override_is_refused_before_any_run(self):
        spec = write_spec(self.folder, [WANDER_PROPERTIES], [1, 2], 100, {"gLogEpok": "50"})
        result = campaign("run", spec)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(result.stderr.strip().splitlines(), [
            "campaign: experiment wander: swarmsim: command line: unknown key 'gLogEpok' "
            "(did you mean gLogEpoch?)"])
        self.assertFalse((self.folder / "campaign").exists())

    def test_what_the_campaign_sets_cannot_be_overridden(self):
        for key, field in (("gMaxIt", "campaign.iterations"), ("gRandomSeed", "campaign.seeds")):
            spec = write_spec(self.folder, [WANDER_PROPERTIES], [1], 100, {key: "7"})
            result = campaign("run", spec, "--dry-run")
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertIn(f"campaign.overrides.{key}: set by {field}", result.stderr)

    def test_every_spec_problem_on_one_line(self):
        spec = self.folder / "two.toml"
        spec.write_text("[campaign]\niterations = 0\nsedes = 3\n[experiments]\nfiles = []\n")
        result = campaign("run", spec)
        self.assertEqual(result.returncode, 2, result.stderr)
        [line] = result.stderr.strip().splitlines()
        self.assertIn("invalid campaign spec: ", line)
        self.assertIn("; ", line)

    def test_a_campaign_folder_that_is_a_file(self):
        spec = write_spec(self.folder, [WANDER_PROPERTIES], [1], 100, SMALL_SWARM)
        a_file = self.folder / "a-file"
        a_file.write_text("x\n")
        for command in ("run", "status"):
            result = campaign(command, spec, "--dir", a_file)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertEqual(result.stderr.strip().splitlines(), [
                f"campaign: {a_file}: the campaign folder exists and is not a directory"])

    def test_a_corrupt_list_of_slurm_jobs(self):
        spec = write_spec(self.folder, [WANDER_PROPERTIES], [1], 100, SMALL_SWARM)
        jobs = self.folder / "campaign" / ".runner" / "slurm-jobs.json"
        jobs.parent.mkdir(parents=True)
        jobs.write_text("{not json")
        for command in ("run", "status"):
            result = campaign(command, spec)
            self.assertEqual(result.returncode, 2, result.stderr)
            [line] = result.stderr.strip().splitlines()
            self.assertIn(f"{jobs}: not the runner's list of Slurm jobs", line)

    def test_a_run_whose_swarmsim_died_counts_as_failed(self):
        spec = write_spec(self.folder, [WANDER_PROPERTIES], [1, 2], 100, SMALL_SWARM)
        self.assertEqual(campaign("run", spec).returncode, 0)
        # seed 2 as a kill -9 of its swarmsim leaves it: run.json "running", the runner's note
        run_json = self.folder / "campaign" / "wander" / "seed-2" / "run.json"
        document = json.loads(run_json.read_text())
        document["status"] = "running"
        run_json.write_text(json.dumps(document))
        note = self.folder / "campaign" / ".runner" / "wander" / "seed-2.failure.json"
        note.parent.mkdir(parents=True, exist_ok=True)
        note.write_text(json.dumps({"reason": "swarmsim killed by signal 9", "exit_code": -9}))
        counts = json.loads(campaign("status", spec, "--json").stdout)
        self.assertEqual([counts[k] for k in ("done", "running", "failed", "to do")],
                         [1, 0, 1, 0])
        self.assertEqual([f["seed"] for f in counts["failed_runs"]], [2])


if __name__ == "__main__":
    unittest.main()
