#!/usr/bin/python3
"""Tests of tools/calibrate with a stand-in simulator (tests/tools/data/fake_swarmsim).

The stand-in's mean_delta_e in epoch k is n v / 400 - 600 + k with k lives ended, so a run of
4 epochs has the lives-weighted mean n v / 400 - 600 + (1+4+9+16)/(1+2+3+4) = n v / 400 - 597.
"""

import csv
import os
from pathlib import Path
import subprocess
import sys
import tempfile
import unittest

HERE = Path(__file__).resolve().parent
CALIBRATE = HERE.parents[1] / "tools" / "calibrate"
FAKE = HERE / "data" / "fake_swarmsim"
sys.path.insert(0, str(HERE.parents[1] / "tools"))
from swarmsim_analysis.calibration import (GridRun, RunMeasure, grid_runs,  # noqa: E402
                                           simulator_command, summarise)
from swarmsim_analysis.calibration_figure import contour_problem, grid_arrays  # noqa: E402


def expected_delta_e(count, value):
    return count * value / 400 - 597


class CalibrateCommandTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.root = Path(cls.folder.name)
        cls.base = cls.root / "base.properties"
        cls.base.write_text("gController = medea_rf\n")
        cls.out = cls.root / "sweep"
        cls.log = cls.root / "calls.log"
        cls.first = cls.calibrate()

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    @classmethod
    def calibrate(cls, *extra, environment=None, binary=FAKE):
        env = dict(os.environ, FAKE_SWARMSIM_LOG=str(cls.log), **(environment or {}))
        command = [str(CALIBRATE), "--counts", "300,1150", "--values",
                   "425", "--seeds", "2", "--iterations", "20000", "--jobs", "2",
                   "--out", str(cls.out), "--binary", str(binary), "--base", str(cls.base),
                   *extra]
        return subprocess.run(command, capture_output=True, text=True, env=env, timeout=300)

    def calls(self):
        return self.log.read_text().splitlines() if self.log.exists() else []

    def read_points(self):
        with (self.out / "calibration.csv").open() as file:
            return {(int(row["token_count"]), float(row["token_value"])): row
                    for row in csv.DictReader(file)}

    def test_01_sweep_runs_every_point_and_measures_it(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        points = self.read_points()
        self.assertEqual(len(points), 2)
        for (count, value), row in points.items():
            self.assertAlmostEqual(float(row["mean_delta_e"]), expected_delta_e(count, value))
            self.assertEqual((row["runs_complete"], row["runs_planned"], row["lives"]),
                             ("2", "2", "20"))
            # lives ended by energy: 0+1+1+2 of 10 per run
            self.assertAlmostEqual(float(row["energy_death_share"]), 0.4)
        for suffix in ("png", "pdf"):
            self.assertTrue((self.out / f"calibration_heat_map.{suffix}").stat().st_size > 0)

    def test_02_command_line_of_each_run(self):
        calls = [c for c in self.calls() if "gTokenCount=300 " in c and "gTokenValue=425 " in c]
        self.assertEqual(len(calls), 2)
        self.assertIn("--set gLearningMode=baseline --set gSeasonLength=0", calls[0])
        self.assertIn(f"-l {self.base}", calls[0])
        self.assertIn("--iterations 20000", calls[0])
        self.assertIn(f"--out {self.out / 'runs' / 'n300-v425'}", calls[0])
        self.assertIn("--quiet", calls[0])

    def test_03_resume_runs_only_what_is_not_complete(self):
        before = len(self.calls())
        again = self.calibrate()
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual(len(self.calls()), before)
        self.assertIn("4 of 4 runs already complete", again.stdout)
        # a run left "running" by a killed sweep is run again, over its old folder
        run_json = self.out / "runs" / "n1150-v425" / "seed-2" / "run.json"
        run_json.write_text('{"status": "running", "results": {}}')
        again = self.calibrate()
        self.assertEqual(again.returncode, 0, again.stderr)
        new_calls = self.calls()[before:]
        self.assertEqual(len(new_calls), 1)
        self.assertIn("--seed 2", new_calls[0])
        self.assertIn("--force", new_calls[0])

    def test_04_runs_of_another_length_are_not_mixed_in(self):
        before = len(self.calls())
        result = self.calibrate("--iterations", "10000", "--plot-only")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(len(self.calls()), before)
        points = self.read_points()
        self.assertEqual(points[(300, 425.0)]["runs_complete"], "0")
        self.assertEqual(points[(300, 425.0)]["mean_delta_e"], "")
        with (self.out / "calibration_runs.csv").open() as file:
            notes = {row["note"] for row in csv.DictReader(file)}
        self.assertEqual(notes, {"not a run of 10000 iterations; excluded"})

    def test_05_failed_runs_are_reported_and_left_out(self):
        for run_json in (self.out / "runs").glob("n300-v*/seed-1/run.json"):
            run_json.unlink()
        result = self.calibrate(environment={"FAKE_SWARMSIM_FAIL_COUNT": "300"})
        self.assertEqual(result.returncode, 1)
        self.assertIn("internal error (on purpose)", result.stderr)
        points = self.read_points()
        self.assertEqual(points[(300, 425.0)]["runs_complete"], "1")
        # the point keeps the complete seed's value; the failed one is not a zero
        self.assertAlmostEqual(float(points[(300, 425.0)]["mean_delta_e"]),
                               expected_delta_e(300, 425))
        with (self.out / "calibration_runs.csv").open() as file:
            runs = {(row["token_count"], row["token_value"], row["seed"]): row
                    for row in csv.DictReader(file)}
        self.assertEqual(runs[("300", "425", "1")]["status"], "missing")
        self.assertEqual(runs[("300", "425", "1")]["mean_delta_e"], "")

    def test_06_missing_base_file_is_bad_input(self):
        missing_base = self.root / "nope.properties"
        self.base.rename(missing_base)
        try:
            result = self.calibrate()
        finally:
            missing_base.rename(self.base)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("no such base file", result.stderr)

    def test_07_simulator_refusal_stops_the_sweep_with_exit_code_2(self):
        for run_json in (self.out / "runs").glob("n1150-v425/seed-*/run.json"):
            run_json.unlink()
        before = len(self.calls())
        result = self.calibrate("--jobs", "1", environment={"FAKE_SWARMSIM_REFUSE": "1"})
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("unknown key 'gLearningMode' (on purpose)", result.stderr)
        self.assertEqual(len(self.calls()) - before, 1)  # the second run was not started

    def test_08_binary_that_writes_nothing_is_a_failure(self):
        for run_json in (self.out / "runs").glob("n1150-v425/seed-*/run.json"):
            run_json.unlink(missing_ok=True)
        result = self.calibrate(binary=Path("/bin/true"))
        self.assertEqual(result.returncode, 1)
        self.assertIn("exited 0 but left no complete run.json", result.stderr)

    def test_09_bad_grid_is_bad_input(self):
        result = self.calibrate("--values", "425,lots")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--values: expected comma-separated numbers", result.stderr)


class CalibrationUnitTest(unittest.TestCase):
    def test_grid_layout_and_command(self):
        runs = grid_runs([300], [425.0, 1150.5], [1], Path("out"))
        self.assertEqual([run.path for run in runs],
                         [Path("out/runs/n300-v425/seed-1"), Path("out/runs/n300-v1150.5/seed-1")])
        command = simulator_command(Path("sim"), Path("b.properties"), runs[0], 100, ["gX=1"])
        self.assertEqual(command, ["sim", "-l", "b.properties", "--set", "gTokenCount=300",
                                   "--set", "gTokenValue=425", "--set", "gLearningMode=baseline",
                                   "--set", "gSeasonLength=0", "--set", "gX=1", "--seed", "1",
                                   "--iterations", "100", "--out", "out/runs/n300-v425/seed-1",
                                   "--quiet"])

    # runs of 10 and 30 lives with means 100 and -100 pool to (1000 - 3000) / 40 = -50
    def test_points_pool_lives(self):
        run_a = GridRun(300, 425.0, 1, Path("a"))
        run_b = GridRun(300, 425.0, 2, Path("b"))
        run_c = GridRun(300, 425.0, 3, Path("c"))
        (point,) = summarise([RunMeasure(run_a, "complete", 10, 100.0, 0.5),
                              RunMeasure(run_b, "complete", 30, -100.0, 0.1),
                              RunMeasure(run_c, "failed")])
        self.assertEqual((point["runs_complete"], point["runs_planned"], point["lives"]), (2, 3, 40))
        self.assertAlmostEqual(point["mean_delta_e"], -50.0)
        self.assertAlmostEqual(point["energy_death_share"], (5 + 3) / 40)
        self.assertAlmostEqual(point["sd_of_run_means"], 200 / 2 ** 0.5)

    def test_contour_needs_a_sign_change_and_a_2x2_grid(self):
        points = [{"token_count": n, "token_value": v, "mean_delta_e": d}
                  for n, v, d in ((100, 200, -5.0), (100, 400, 3.0), (200, 200, 1.0),
                                  (200, 400, None))]
        counts, values, delta_e = grid_arrays(points)
        self.assertEqual(list(counts), [100, 200])
        self.assertEqual(delta_e[1][0], 3.0)  # rows are values, columns counts
        self.assertIsNone(contour_problem(counts, values, delta_e))
        self.assertIn("does not change sign", contour_problem(counts, values, abs(delta_e)))
        self.assertIn("at least 2 counts", contour_problem(counts[:1], values, delta_e[:, :1]))


if __name__ == "__main__":
    unittest.main()
