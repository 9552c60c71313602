"""Resume on a tiny real campaign (config/wander.properties): kill the runner
with SIGKILL or SIGTERM mid-campaign, rerun, and every run is complete exactly
once with outputs identical to an uninterrupted campaign."""

import json
import os
import signal
import tempfile
import unittest
from pathlib import Path

from campaign_testlib import (WANDER_PROPERTIES, CampaignTestCase, campaign, completed_run_dirs,
                              run_json, start_campaign, swarmsim_processes_writing_to, wait_until,
                              write_spec)

SEEDS = [1, 2, 3, 4]
RUN_NAMES = [f"wander/seed-{seed}" for seed in SEEDS]
# a small swarm for a short while (one logging epoch): quick runs, kept busy 2 at a time
ITERATIONS = 1000
OVERRIDES = {"gInitialNumberOfRobots": "20"}


class ResumeTest(CampaignTestCase):
    @classmethod
    def setUpClass(cls):
        """The campaign run once without interruption, the reference for every test."""
        cls._reference = tempfile.TemporaryDirectory(prefix="campaign-reference-")
        cls.reference_dir = Path(cls._reference.name) / "reference"
        spec = write_spec(Path(cls._reference.name), [WANDER_PROPERTIES], SEEDS, ITERATIONS, OVERRIDES)
        result = campaign("run", spec, "--dir", cls.reference_dir, "--jobs", "2")
        if result.returncode != 0 or len(completed_run_dirs(cls.reference_dir)) != len(SEEDS):
            cls._reference.cleanup()
            raise AssertionError(f"the reference campaign failed: {result.stderr}")

    @classmethod
    def tearDownClass(cls):
        cls._reference.cleanup()

    def setUp(self):
        super().setUp()
        self.spec = write_spec(self.folder, [WANDER_PROPERTIES], SEEDS, ITERATIONS, OVERRIDES)

    def interrupt_mid_campaign(self, campaign_dir, signal_number):
        """Starts the runner, waits for a first complete run, sends the signal."""
        runner = start_campaign("run", self.spec, "--dir", campaign_dir, "--jobs", "2")
        started = wait_until(lambda: len(completed_run_dirs(campaign_dir)) >= 1, timeout=60,
                             interval=0.01)
        self.assertTrue(started, "no run completed within 60 s")
        runner.send_signal(signal_number)
        _, stderr = runner.communicate(timeout=30)
        return runner.returncode, stderr

    def assert_resumes_exactly_once(self, campaign_dir, reference_dir):
        """After an interruption: children gone, rerun completes only what was not complete."""
        # the killed runner's swarmsim children die with it
        self.assertTrue(wait_until(lambda: not swarmsim_processes_writing_to(campaign_dir), 5),
                        f"orphan swarmsim processes: {swarmsim_processes_writing_to(campaign_dir)}")
        done_before = completed_run_dirs(campaign_dir)
        self.assertLess(len(done_before), len(SEEDS), "the runner finished before the kill")
        stamps = {d: (d / "run.json").stat().st_mtime_ns for d in done_before}

        status = campaign("status", self.spec, "--dir", campaign_dir, "--json")
        counts = json.loads(status.stdout)
        self.assertEqual((counts["done"], counts["running"], counts["failed"], counts["to do"]),
                         (len(done_before), 0, 0, len(SEEDS) - len(done_before)))

        resumed = campaign("run", self.spec, "--dir", campaign_dir, "--jobs", "2")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertIn(f"{len(done_before)} complete, {len(SEEDS) - len(done_before)} to run",
                      resumed.stderr)
        # runs complete before the kill were not run again
        for run_dir, stamp in stamps.items():
            self.assertEqual((run_dir / "run.json").stat().st_mtime_ns, stamp, run_dir)
        self.assertEqual(len(completed_run_dirs(campaign_dir)), len(SEEDS))
        self.assertSameOutputs(reference_dir, campaign_dir, RUN_NAMES)

        # a third run has nothing left to do
        again = campaign("run", self.spec, "--dir", campaign_dir)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn(f"{len(SEEDS)} complete, 0 to run", again.stderr)

    # SIGKILL: the runner cannot clean up; PR_SET_PDEATHSIG takes its children down
    def test_sigkill_then_resume(self):
        campaign_dir = self.folder / "killed"
        returncode, _ = self.interrupt_mid_campaign(campaign_dir, signal.SIGKILL)
        self.assertEqual(returncode, -signal.SIGKILL)
        self.assert_resumes_exactly_once(campaign_dir, self.reference_dir)

    # SIGTERM (and SIGINT alike): the runner stops its children and exits 130
    def test_sigterm_then_resume(self):
        campaign_dir = self.folder / "terminated"
        returncode, stderr = self.interrupt_mid_campaign(campaign_dir, signal.SIGTERM)
        self.assertEqual(returncode, 130, stderr)
        self.assertIn("stopped by SIGTERM", stderr)
        self.assert_resumes_exactly_once(campaign_dir, self.reference_dir)

    # a runner working on a folder keeps a second one out (exit 3); SIGINT clears its run
    def test_second_runner_is_refused(self):
        long_spec = write_spec(self.folder, [WANDER_PROPERTIES], [1], 10_000_000, name="long")
        campaign_dir = self.folder / "campaign"
        runner = start_campaign("run", long_spec, "--jobs", "1")
        try:
            # swarmsim marks its run dir "running" once it has started
            self.assertTrue(wait_until(
                lambda: (run_json(campaign_dir / "wander" / "seed-1") or {}).get("status") == "running",
                30))
            second = campaign("run", long_spec)
            self.assertEqual(second.returncode, 3, second.stderr)
            self.assertIn("another runner is working on", second.stderr)
            status = json.loads(campaign("status", long_spec, "--json").stdout)
            self.assertTrue(status["local_runner"])
            self.assertEqual((status["running"], status["to do"]), (1, 0))
        finally:
            runner.send_signal(signal.SIGINT)
            _, stderr = runner.communicate(timeout=30)
        self.assertEqual(runner.returncode, 130, stderr)
        self.assertIn("stopped by SIGINT", stderr)
        self.assertFalse(swarmsim_processes_writing_to(campaign_dir))
        status = json.loads(campaign("status", long_spec, "--json").stdout)
        self.assertEqual((status["local_runner"], status["running"], status["to do"]), (False, 0, 1))
        self.assertFalse((campaign_dir / "wander" / "seed-1").exists())


    # a SIGKILLed runner's children die with it instead of running on (here: for minutes)
    def test_children_die_with_a_killed_runner(self):
        long_spec = write_spec(self.folder, [WANDER_PROPERTIES], [1, 2], 10_000_000, name="long")
        campaign_dir = self.folder / "campaign"
        runner = start_campaign("run", long_spec, "--jobs", "2")
        children = []
        try:
            self.assertTrue(wait_until(lambda: len(swarmsim_processes_writing_to(campaign_dir)) == 2 and all(
                (run_json(campaign_dir / "wander" / f"seed-{seed}") or {}).get("status") == "running"
                for seed in (1, 2)), 30))
            children = swarmsim_processes_writing_to(campaign_dir)
            runner.kill()
            runner.communicate(timeout=30)
            self.assertTrue(wait_until(lambda: not swarmsim_processes_writing_to(campaign_dir), 5),
                            f"swarmsim {swarmsim_processes_writing_to(campaign_dir)} outlived the runner")
        finally:
            for pid in swarmsim_processes_writing_to(campaign_dir):
                if pid in children:
                    os.kill(pid, signal.SIGKILL)
        status = json.loads(campaign("status", long_spec, "--json").stdout)
        self.assertEqual((status["running"], status["to do"], status["interrupted"]), (0, 2, 2))


if __name__ == "__main__":
    unittest.main()
