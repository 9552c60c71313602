#!/usr/bin/python3
"""Tests of tools/compare: same bits and speed of two real builds."""

from pathlib import Path
import re
import subprocess
import tempfile
import unittest

ROOT = Path(__file__).resolve().parents[2]
COMPARE = ROOT / "tools" / "compare"
BUILD = ROOT / "build"


def compare(*args):
    return subprocess.run([str(COMPARE), *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=900)


class CompareTest(unittest.TestCase):
    def test_a_build_against_itself_has_the_same_bits_and_a_speed_table(self):
        done = compare("--build", str(BUILD), "--rounds", "1", "--iterations", "20",
                       "--hash-iterations", "30")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        lines = done.stdout.splitlines()
        same = [line for line in lines if re.match(r"^\s+\S+\s+same\s+[0-9a-f]{16}$", line)]
        self.assertEqual(len(same), 5, done.stdout)
        rows = [re.match(r"^\s+(\S+)\s+(\d+)\s+(\d+)\s+([\d.]+)$", line) for line in lines]
        rows = [m for m in rows if m]
        self.assertEqual([m.group(1) for m in rows],
                         ["wander-2x1150", "wander-2x300", "medea-evo_il-scarce",
                          "medea-evo_il-balanced", "medea-evo_il-abundant"])
        for m in rows:
            self.assertGreater(int(m.group(2)), 0)
            self.assertAlmostEqual(float(m.group(4)), int(m.group(2)) / int(m.group(3)), places=2)

    def test_a_build_with_other_results_differs_and_exits_1(self):
        # the other "build": the same binaries, run with a respawn delay one shorter
        with tempfile.TemporaryDirectory() as other:
            for name, extra in (("swarmsim", " --set gTokenRespawnDelay=499"),
                                ("swarmsim_bench", "")):
                script = Path(other) / name
                script.write_text(f'#!/bin/sh\nexec "{BUILD / name}" "$@"{extra}\n')
                script.chmod(0o755)
            done = compare("--build", other, "--no-speed", "--hash-iterations", "600")
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertEqual(done.stdout.count("DIFFER"), 5, done.stdout)
        self.assertNotIn("robot-steps per second", done.stdout)

    def test_micro_benchmarks_of_a_build_against_itself_have_a_median_table(self):
        done = compare("--build", str(BUILD), "--rounds", "1", "--hash-iterations", "30",
                       "--micro", "^BM_ElmanStep$")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn("micro-benchmarks (median of 1 alternating runs", done.stdout)
        self.assertNotIn("robot-steps per second", done.stdout)
        rows = [re.match(r"^\s+(\S+)\s+([\d.]+)\s+([\d.]+)\s+(\w+)\s+([\d.]+)\s+([\d.]+)$", line)
                for line in done.stdout.splitlines()]
        rows = [m for m in rows if m]
        self.assertEqual([m.group(1) for m in rows], ["BM_ElmanStep"], done.stdout)
        this, other = float(rows[0].group(2)), float(rows[0].group(3))
        self.assertGreater(this, 0)
        self.assertEqual(rows[0].group(4), "ns")
        self.assertAlmostEqual(float(rows[0].group(5)), other / this, places=2)
        # one round: its own ratio is the paired median
        self.assertAlmostEqual(float(rows[0].group(6)), other / this, places=2)

    def test_bad_usage_is_exit_2_with_a_reason(self):
        cases = (((), "--rev REV or --build DIR"),
                 (("--build", "/no/such/build"), "/no/such/build/swarmsim is missing"),
                 (("--rev", "no-such-revision-xyz"), "no such revision"),
                 (("--build", str(BUILD), "--rounds", "0"), "positive whole number"),
                 (("--build", str(BUILD), "--cpu", "999"), "takes a processor from 0 to"),
                 (("--speed",), "unknown option '--speed'"),
                 (("--build", str(BUILD), "--micro", "^noSuchBenchmark$"),
                  "no micro-benchmark matches '^noSuchBenchmark$'"),
                 (("--build", str(BUILD), "--micro", "BM_", "--no-speed"),
                  "--no-speed and --micro exclude each other"),
                 (("--build", str(BUILD), "--micro"), "--micro needs a benchmark name pattern"))
        for args, reason in cases:
            done = compare(*args)
            self.assertEqual(done.returncode, 2, args)
            self.assertIn(reason, done.stderr, args)


if __name__ == "__main__":
    unittest.main()
