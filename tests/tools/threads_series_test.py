#!/usr/bin/python3
"""Tests of tools/bench/threads_series: whole runs at one and two threads, their ratio and hashes."""

from pathlib import Path
import re
import subprocess
import unittest

ROOT = Path(__file__).resolve().parents[2]
SERIES = ROOT / "tools" / "bench" / "threads_series"


def series(*args):
    return subprocess.run([str(SERIES), *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)


class ThreadsSeriesTest(unittest.TestCase):
    def test_two_rounds_alternate_and_agree_on_one_hash(self):
        done = series("--rounds", "2", "--iterations", "40", "config/wander.properties",
                      "gSnapshots=false")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        rounds = re.findall(r"^round (\d) \((\d), (\d)\): one thread ([\d.]+) M, two ([\d.]+) M "
                            r"robot-steps/s, ratio ([\d.]+)$", done.stdout, re.M)
        self.assertEqual([(r[0], r[1], r[2]) for r in rounds], [("0", "1", "2"), ("1", "2", "1")])
        for _, _, _, one, two, ratio in rounds:
            self.assertGreater(float(one), 0)
            self.assertAlmostEqual(float(ratio), float(two) / float(one), delta=0.002)
        self.assertRegex(done.stdout, r"median ratio [\d.]+ \([\d.]+-[\d.]+ over 2 rounds\)")
        self.assertRegex(done.stdout, r"state hash [0-9a-f]{16} at one and two threads, every run")

    def test_bad_input_is_one_line_and_exit_2(self):
        for args, expected in ((("--rounds", "0", "config/wander.properties"), "positive whole"),
                               (("no/such.properties",), "no such file"),
                               (("config/wander.properties", "gSnapshots"), "is not KEY=VALUE"),
                               ((), "a .properties file is needed")):
            done = series(*args)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertEqual(len(done.stderr.splitlines()), 1, done.stderr)
            self.assertIn(expected, done.stderr)

    def test_a_key_swarmsim_refuses_passes_its_exit_2_on(self):
        done = series("--rounds", "1", "--iterations", "5", "config/wander.properties",
                      "gNoSuchKey=1")
        self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
        self.assertIn("gNoSuchKey", done.stderr)


if __name__ == "__main__":
    unittest.main()
