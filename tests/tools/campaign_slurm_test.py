"""The Slurm backend against a real Slurm: runs tests/slurm/run_slurm_test.sh,
which starts a private slurmctld + slurmd, runs a tiny campaign as a job array
and compares it with the local backend. Its exit code 77 (cannot start Slurm
here: not root, ports busy, packages not installable) is a skip with the reason."""

import subprocess
import unittest

from campaign_testlib import REPO

SLURM_TEST = REPO / "tests" / "slurm" / "run_slurm_test.sh"
SKIPPED = 77


class SlurmBackendTest(unittest.TestCase):
    def test_campaign_through_real_slurm(self):
        result = subprocess.run(["bash", str(SLURM_TEST)], capture_output=True, text=True,
                                timeout=900)
        output = result.stdout + result.stderr
        if result.returncode == SKIPPED:
            self.skipTest(output.strip().splitlines()[-1])
        self.assertEqual(result.returncode, 0, output)
        self.assertIn("slurm test: PASSED", result.stdout)


if __name__ == "__main__":
    unittest.main()
