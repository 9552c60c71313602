"""The Slurm job array without Slurm: the task table mapping, the #SBATCH lines,
--dry-run, and the job script run by hand as array task N (real swarmsim)."""

import json
import os
import shutil
import subprocess
import unittest

from campaign_testlib import WANDER_PROPERTIES, CampaignTestCase, campaign, run_json, write_spec

from swarmsim_campaign.slurm import SlurmOptions, job_script, read_task_table, write_task_table
from swarmsim_campaign.spec import load_spec


class TaskTableTest(CampaignTestCase):
    needs_simulator = False

    # task ids 0..K-1 map to the runs in order and read back unchanged
    def test_table_round_trip(self):
        spec = load_spec(write_spec(self.folder, [WANDER_PROPERTIES], [2, 7, 9], 10))
        runs = spec.runs()
        table = self.folder / "tasks.tsv"
        write_task_table(table, runs)
        rows = read_task_table(table)
        self.assertEqual(sorted(rows), [0, 1, 2])
        for task_id, run in enumerate(runs):
            self.assertEqual(rows[task_id], {
                "task_id": str(task_id), "experiment": "wander", "seed": str(run.seed),
                "run_dir": str(run.run_dir), "properties": str(WANDER_PROPERTIES),
                "settings": ""})

    # the array covers exactly the K tasks and the options become #SBATCH lines
    def test_script_header(self):
        spec = load_spec(write_spec(self.folder, [WANDER_PROPERTIES], [1, 2, 3, 4, 5], 10,
                                    overrides={"gWanderSpeed": "0.5 "}))
        script = job_script(spec, self.folder / "sub", 5,
                            SlurmOptions(partition="debug", time="01:00:00", mem="1G",
                                         cpus_per_task=1, array_limit=2))
        lines = script.splitlines()
        self.assertEqual(lines[0], "#!/bin/bash")
        for expected in ("#SBATCH --array=0-4%2", "#SBATCH --partition=debug",
                         "#SBATCH --time=01:00:00", "#SBATCH --mem=1G", "#SBATCH --cpus-per-task=1"):
            self.assertIn(expected, lines)
        self.assertIn("--set 'gWanderSpeed=0.5 '", script)
        no_options = job_script(spec, self.folder / "sub", 5, SlurmOptions())
        self.assertIn("#SBATCH --array=0-4", no_options.splitlines())
        self.assertNotIn("--partition", no_options)


class JobScriptTest(CampaignTestCase):
    # --dry-run writes the script for the pending runs only and submits nothing
    def test_dry_run_then_run_task_by_hand(self):
        spec_path = write_spec(self.folder, [WANDER_PROPERTIES], [1, 2, 3], 1000,
                               {"gInitialNumberOfRobots": "20"})
        campaign_dir = self.folder / "campaign"
        # run seed 2 locally first: the array then covers seeds 1 and 3
        local = campaign("run", spec_path, "--jobs", "1")
        self.assertEqual(local.returncode, 0, local.stderr)
        (campaign_dir / "wander" / "seed-1").rename(self.folder / "local-seed-1")
        shutil.rmtree(campaign_dir / "wander" / "seed-3")

        result = campaign("run", spec_path, "--backend", "slurm", "--dry-run")
        self.assertEqual(result.returncode, 0, result.stderr)
        scripts = list((campaign_dir / "slurm").glob("*/job.sh"))
        self.assertEqual(len(scripts), 1)
        self.assertIn("#SBATCH --array=0-1", scripts[0].read_text().splitlines())
        rows = read_task_table(scripts[0].parent / "tasks.tsv")
        self.assertEqual([(row["task_id"], row["seed"]) for row in rows.values()], [("0", "1"), ("1", "3")])
        self.assertFalse((campaign_dir / ".runner" / "slurm-jobs.json").exists())

        # task 0 runs seed 1 as the local runner did: same outputs
        environment = dict(os.environ, SLURM_ARRAY_TASK_ID="0", SLURM_JOB_ID="test")
        task = subprocess.run(["bash", str(scripts[0])], env=environment, capture_output=True,
                              text=True, timeout=120)
        self.assertEqual(task.returncode, 0, task.stderr)
        self.assertIn("wander seed 1: complete", task.stdout)
        self.assertEqual(run_json(campaign_dir / "wander" / "seed-1")["status"], "complete")
        self.assertIsNone(run_json(campaign_dir / "wander" / "seed-3"))
        (self.folder / "reference").mkdir()
        (self.folder / "local-seed-1").rename(self.folder / "reference" / "seed-1")
        self.assertSameOutputs(self.folder / "reference", campaign_dir / "wander", ["seed-1"])

        # a task whose run is complete leaves it alone; an unknown task id fails
        mtime = (campaign_dir / "wander" / "seed-1" / "run.json").stat().st_mtime_ns
        again = subprocess.run(["bash", str(scripts[0])], env=environment, capture_output=True,
                               text=True, timeout=60)
        self.assertIn("already complete", again.stdout)
        self.assertEqual((campaign_dir / "wander" / "seed-1" / "run.json").stat().st_mtime_ns, mtime)
        unknown = subprocess.run(["bash", str(scripts[0])], capture_output=True, text=True,
                                 env=dict(os.environ, SLURM_ARRAY_TASK_ID="5"), timeout=60)
        self.assertEqual(unknown.returncode, 2)
        self.assertIn("task 5 is not in", unknown.stderr)

    # a task whose swarmsim fails (an arena image that is not there: exit 2) leaves the failure
    # note status reads
    def test_failed_task(self):
        spec_path = write_spec(self.folder, [WANDER_PROPERTIES], [1, 2], 100,
                               {"gEnvironmentImageFilename": str(self.folder / "no-arena.png")})
        result = campaign("run", spec_path, "--backend", "slurm", "--dry-run")
        self.assertEqual(result.returncode, 0, result.stderr)
        [script] = (self.folder / "campaign" / "slurm").glob("*/job.sh")
        task = subprocess.run(["bash", str(script)], capture_output=True, text=True, timeout=60,
                              env=dict(os.environ, SLURM_ARRAY_TASK_ID="1", SLURM_JOB_ID="77"))
        self.assertEqual(task.returncode, 2, task.stderr)
        self.assertIn("wander seed 2: FAILED, swarmsim exited with code 2", task.stderr)
        status = json.loads(campaign("status", spec_path, "--json").stdout)
        self.assertEqual((status["done"], status["failed"], status["to do"]), (0, 1, 1))
        [failed] = status["failed_runs"]
        self.assertEqual((failed["seed"], failed["reason"]), (2, "swarmsim exited with code 2 (Slurm job 77)"))
        with open(failed["log"]) as log:
            self.assertIn("gEnvironmentImageFilename", log.read())

    # with Slurm jobs on record and no Slurm to ask, nothing runs: they might still be running
    def test_unreachable_slurm_blocks_runs(self):
        spec_path = write_spec(self.folder, [WANDER_PROPERTIES], [1], 100)
        jobs = self.folder / "campaign" / ".runner" / "slurm-jobs.json"
        jobs.parent.mkdir(parents=True)
        jobs.write_text(json.dumps([{"job_id": "4242", "script": "job.sh", "tasks": 1}]))
        # a machine without Slurm's commands: an empty PATH
        (self.folder / "empty-bin").mkdir()
        no_slurm = {"PATH": str(self.folder / "empty-bin")}
        refused = campaign("run", spec_path, environment=no_slurm)
        self.assertEqual(refused.returncode, 3, refused.stderr)
        self.assertIn("cannot tell whether this campaign's Slurm jobs still run (squeue not found",
                      refused.stderr)
        self.assertIn(str(jobs), refused.stderr)
        self.assertFalse((self.folder / "campaign" / "wander").exists())
        status = json.loads(campaign("status", spec_path, "--json", environment=no_slurm).stdout)
        self.assertEqual(status["active_slurm_jobs"], ["unknown"])
        # once the record is removed, as the message says, the run goes ahead
        jobs.unlink()
        self.assertEqual(campaign("run", spec_path, environment=no_slurm).returncode, 0)


if __name__ == "__main__":
    unittest.main()
