#!/usr/bin/python3
"""Tests of tools/profile: callgrind counts per robot-step of a short real run."""

from pathlib import Path
import re
import subprocess
import unittest

ROOT = Path(__file__).resolve().parents[2]
PROFILE = ROOT / "tools" / "profile"


def profile(*args):
    return subprocess.run([str(PROFILE), *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)


class ProfileTest(unittest.TestCase):
    def test_counts_per_robot_step_of_a_wander_run(self):
        done = profile("w=config/wander.properties,gTokenCount=300,gInitialNumberOfRobots=40", "4")
        self.assertEqual(done.returncode, 0, done.stderr)
        lines = done.stdout.splitlines()
        self.assertIn("4 iterations x 40 robots", lines[0])
        rows = [re.match(r"^\s*(\d+)\s+([\d.]+)\s+(\S.*)$", line) for line in lines[2:]]
        self.assertTrue(all(rows), done.stdout)
        counts = {m.group(3): int(m.group(1)) for m in rows}
        # the total first, then the functions, largest first; ray casting leads
        self.assertEqual(rows[0].group(3), "total")
        self.assertEqual(rows[1].group(3), "swarmsim::RayCaster::castFan")
        listed = [int(m.group(1)) for m in rows[1:]]
        self.assertEqual(listed, sorted(listed, reverse=True))
        self.assertLess(sum(listed), counts["total"] * 1.01)
        self.assertGreater(counts["swarmsim::RayCaster::castFan"], 100)

    def test_a_missing_file_is_a_usage_error(self):
        done = profile("w=config/no_such.properties", "4")
        self.assertEqual(done.returncode, 2)
        self.assertIn("no_such.properties", done.stderr)


if __name__ == "__main__":
    unittest.main()
