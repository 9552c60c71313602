#!/usr/bin/python3
"""tools/analyze and tools/calibrate on short runs of the real simulator.

Uses $SWARMSIM_BINARY (set by CTest) or build/swarmsim, with the mEDEA_rf plugin beside it in
plugins/medea_rf.so; skipped when either is not built.
"""

import csv
import json
import os
from pathlib import Path
import subprocess
import tempfile
import unittest

REPOSITORY = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", REPOSITORY / "build" / "swarmsim"))
PLUGIN = BINARY.parent / "plugins" / "medea_rf.so"
CONFIGS = REPOSITORY / "config" / "gecco2017"
ITERATIONS = 5000  # one full logging epoch: epochs.csv holds full epochs only
SMALL_SWARM = "gInitialNumberOfRobots=20"  # the file formats do not depend on the swarm size


@unittest.skipUnless(BINARY.is_file() and PLUGIN.is_file(),
                     f"needs {BINARY} and {PLUGIN} (build the project first)")
class RealBinaryTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.root = Path(cls.folder.name)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def run_tool(self, *command):
        result = subprocess.run([str(part) for part in command], capture_output=True, text=True,
                                timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        return result

    def test_analyze_reads_what_the_simulator_writes(self):
        campaign = self.root / "campaign"
        for experiment in ("scarce-s5000-baseline", "scarce-s5000-evo_il"):
            for seed in (1, 2):
                self.run_tool(BINARY, "-l", CONFIGS / f"{experiment}.properties", "--seed", seed,
                              "--iterations", ITERATIONS, "--set", SMALL_SWARM, "--out",
                              campaign / experiment / f"seed-{seed}", "--quiet")
        self.run_tool(REPOSITORY / "tools" / "analyze", campaign)
        out = campaign / "analysis"
        with (out / "results.csv").open() as file:
            rows = list(csv.DictReader(file))
        self.assertEqual(len(rows), 4)
        for row in rows:
            self.assertEqual(row["status"], "complete")
            info = json.loads((campaign / row["experiment"] / f"seed-{row['seed']}" /
                               "run.json").read_text())
            expected = info["results"]["end_total_token_ratio"]
            self.assertEqual(row["end_total_token_ratio"],
                             "" if expected is None else repr(float(expected)))
        for name in ("report.md", "tables/table1_medians_vs_baseline.tex",
                     "figures/p_minus_n_s5000.png", "figures/end_values_boxplots.pdf"):
            self.assertTrue((out / name).is_file(), name)

    def test_calibrate_measures_lives_weighted_delta_e(self):
        out = self.root / "calibration"
        self.run_tool(REPOSITORY / "tools" / "calibrate", "--counts", "300,1150", "--values",
                      "425", "--seeds", "1", "--iterations", ITERATIONS, "--out", out,
                      "--binary", BINARY, "--base", CONFIGS / "base.properties",
                      "--set", SMALL_SWARM)
        with (out / "calibration.csv").open() as file:
            points = {int(row["token_count"]): row for row in csv.DictReader(file)}
        for count in (300, 1150):
            # the same mean worked out here from the run's own epochs.csv
            with (out / "runs" / f"n{count}-v425" / "seed-1" / "epochs.csv").open() as file:
                epochs = list(csv.DictReader(file))
            weighted = lives = 0.0
            for epoch in epochs:
                ended = float(epoch["lives_ended_energy"]) + float(epoch["lives_ended_age"])
                if ended > 0 and epoch["mean_delta_e"] != "":
                    weighted += float(epoch["mean_delta_e"]) * ended
                    lives += ended
            self.assertGreater(lives, 0)
            self.assertAlmostEqual(float(points[count]["mean_delta_e"]), weighted / lives)
            self.assertEqual(int(points[count]["lives"]), lives)
        self.assertTrue((out / "calibration_heat_map.png").is_file())


if __name__ == "__main__":
    unittest.main()
