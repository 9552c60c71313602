#!/usr/bin/python3
"""The δE = 0 root finder of tools/calibrate --roots, on synthetic surfaces with a known zero
line (no simulator), and tools/calibrate --roots end to end with the stand-in simulator."""

import csv
import json
import os
from pathlib import Path
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = Path(__file__).resolve().parent
CALIBRATE = HERE.parents[1] / "tools" / "calibrate"
FAKE = HERE / "data" / "fake_swarmsim"
sys.path.insert(0, str(HERE.parents[1] / "tools"))
from swarmsim_analysis.calibration_roots import (find_root, first_sign_change,  # noqa: E402
                                                 fit_root)

COARSE = [200.0, 425.0, 625.0, 900.0, 1150.0, 1500.0]


# δE = n v / 400 − 600 plus N(0, sd) per (count, value, seed): zero at v = 240000 / n
def noisy_surface(sd: float, calls: list | None = None):
    def measure(count, values, seeds):
        if calls is not None:
            calls.append((count, tuple(values), tuple(seeds)))
        result = {}
        for value in values:
            for seed in seeds:
                rng = np.random.default_rng([count, int(value), seed])
                result[(value, seed)] = count * value / 400 - 600 + rng.normal(0, sd)
        return result
    return measure


class FitRootTest(unittest.TestCase):
    def test_an_exact_line_has_its_root_and_no_width(self):
        # δE = 3 v − 1500: root 500
        fit = fit_root([(v, 3 * v - 1500) for v in (450, 500, 550, 450, 550)])
        self.assertAlmostEqual(fit.root, 500)
        self.assertAlmostEqual(fit.slope, 3)
        self.assertAlmostEqual(fit.low, 500)
        self.assertAlmostEqual(fit.high, 500)

    def test_the_interval_covers_the_true_root_about_95_percent_of_the_time(self):
        rng = np.random.default_rng(7)
        covered, trials = 0, 400
        for _ in range(trials):
            values = np.repeat([450.0, 500.0, 550.0], 6)
            fit = fit_root(list(zip(values, 3 * values - 1500 + rng.normal(0, 40, values.size))))
            covered += fit.low <= 500 <= fit.high
        self.assertGreater(covered / trials, 0.91)
        self.assertLess(covered / trials, 0.99)

    def test_a_slope_lost_in_the_noise_gives_no_bounded_interval(self):
        rng = np.random.default_rng(3)
        values = [450.0, 500.0, 550.0] * 2
        fit = fit_root([(v, 0.01 * v - 5 + rng.normal(0, 100)) for v in values])
        self.assertIsNone(fit.low)
        self.assertIsNone(fit.high)

    def test_first_sign_change_interpolates(self):
        self.assertEqual(first_sign_change({200.0: -100.0, 400.0: 100.0, 600.0: 300.0}),
                         (300.0, 400.0))
        self.assertIsNone(first_sign_change({200.0: 5.0, 400.0: 10.0}))


class FindRootTest(unittest.TestCase):
    def test_the_known_zero_line_is_found_within_five_percent(self):
        for count in (300, 625, 1150):
            with self.subTest(count=count):
                truth = 240000 / count
                point = find_root(count, noisy_surface(sd=80), COARSE, start_seeds=3)
                self.assertEqual(point.status, "converged", point)
                self.assertLessEqual(point.half_width_share, 0.05)
                self.assertLess(abs(point.value - truth), 0.05 * truth)

    def test_the_searched_intervals_cover_the_truth_about_95_percent_of_the_time(self):
        points = [find_root(625, noisy_surface(sd=80), COARSE, first_seed=1 + 100 * trial)
                  for trial in range(60)]
        covered = sum(p.low <= 384 <= p.high for p in points if p.status == "converged")
        self.assertTrue(all(p.status == "converged" for p in points))
        self.assertGreater(covered / len(points), 0.85)

    def test_more_noise_takes_more_seeds(self):
        quiet, loud = [], []
        find_root(625, noisy_surface(sd=10, calls=quiet), COARSE)
        point = find_root(625, noisy_surface(sd=150, calls=loud), COARSE)
        self.assertEqual(point.status, "converged", point)
        self.assertGreater(max(len(s) for _, _, s in loud), max(len(s) for _, _, s in quiet))

    def test_a_budget_too_small_is_reported_as_such(self):
        point = find_root(625, noisy_surface(sd=600), COARSE, start_seeds=2, max_seeds=4,
                          max_rounds=3)
        self.assertEqual(point.status, "budget")
        self.assertTrue(point.note)
        self.assertTrue(point.half_width_share is None or point.half_width_share > 0.05)

    def test_no_sign_change_in_the_bracket(self):
        point = find_root(5000, noisy_surface(sd=1), COARSE)
        self.assertEqual(point.status, "no sign change")
        self.assertIn("positive at every value", point.note)
        self.assertIsNone(point.value)


class CalibrateRootsCommandTest(unittest.TestCase):
    """The stand-in's run mean δE is n v / 400 − 597 plus a seed-only spread (fake_swarmsim):
    zero at v = 238800 / n."""

    def test_roots_mode_end_to_end(self):
        with tempfile.TemporaryDirectory() as folder:
            root = Path(folder)
            base = root / "base.properties"
            base.write_text("gController = medea_rf\n")
            out = root / "calibration"
            command = [str(CALIBRATE), "--roots", "--counts", "300,1150", "--values",
                       "200,625,1150", "--seeds", "3", "--iterations", "20000", "--jobs", "2",
                       "--out", str(out), "--binary", str(FAKE), "--base", str(base),
                       "--set", "gRobotDiameter=5"]
            env = dict(os.environ, FAKE_SWARMSIM_NOISE="20", FAKE_SWARMSIM_LOG=str(root / "log"))
            result = subprocess.run(command, capture_output=True, text=True, env=env,
                                    timeout=600)
            self.assertEqual(result.returncode, 0, result.stderr)
            with (out / "roots.csv").open() as file:
                rows = list(csv.DictReader(file))
            self.assertEqual([r["token_count"] for r in rows], ["300", "1150"])
            for row in rows:
                truth = 238800 / int(row["token_count"])
                self.assertEqual(row["status"], "converged", row)
                self.assertLessEqual(float(row["low"]), truth)
                self.assertGreaterEqual(float(row["high"]), truth)
                self.assertIn(f"n={row['token_count']}: v = ", result.stdout)
            document = json.loads((out / "roots.json").read_text())
            self.assertEqual(document["settings"], ["gRobotDiameter=5"])
            self.assertEqual(len(document["points"]), 2)
            self.assertIn("--set gRobotDiameter=5", (root / "log").read_text())
            self.assertTrue((out / "calibration_heat_map.png").stat().st_size > 0)
            # the same folder with other --set pairs is refused: one line, exit 2
            again = subprocess.run(command[:-1] + ["gRobotDiameter=6"], capture_output=True,
                                   text=True, env=env, timeout=60)
            self.assertEqual(again.returncode, 2)
            self.assertEqual(len(again.stderr.strip().splitlines()), 1, again.stderr)
            self.assertIn("use another --out", again.stderr)


if __name__ == "__main__":
    unittest.main()
