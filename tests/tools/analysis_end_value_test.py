#!/usr/bin/python3
"""The two readings of a run's end value: the final gEndWindow iterations (run.json) and the
ratio of the last complete season (seasons.csv, the paper's "at the end of the season"); and
the --dependence table over either, and over a range of seeds."""

import json
from pathlib import Path
import shutil
import subprocess
import sys
import tempfile
import unittest

import pandas as pd

HERE = Path(__file__).resolve().parent
ANALYZE = HERE.parents[1] / "tools" / "analyze"
sys.path[:0] = [str(HERE.parents[1] / "tools"), str(HERE / "data")]
from fixture_campaign import write_run  # noqa: E402
from swarmsim_analysis.logs import season_end_ratio  # noqa: E402


def seasons(rows):
    return pd.DataFrame(rows, columns=["season", "start_iteration", "end_iteration",
                                       "positive_type", "positive_tokens", "negative_tokens",
                                       "normalised_p_minus_n"])


class SeasonEndRatioTest(unittest.TestCase):
    def test_the_last_complete_season(self):
        # seasons of 15,000 in a 40,000-iteration run: the third is cut short at 10,000, so the
        # second (60 positive, 40 negative) is the last complete one: 0.6
        table = seasons([[0, 0, 14999, 0, 30, 70, 0], [1, 15000, 29999, 1, 60, 40, 0],
                         [2, 30000, 39999, 0, 99, 1, 0]])
        self.assertEqual(season_end_ratio(table, 15000), 0.6)
        # a static run is one season, the whole run
        self.assertEqual(season_end_ratio(seasons([[0, 0, 39999, 0, 3, 1, 0]]), 0), 0.75)
        # none complete, or nothing collected in the last one: undefined, never 0 or 0.5
        self.assertIsNone(season_end_ratio(table.iloc[2:], 15000))
        self.assertIsNone(season_end_ratio(seasons([[0, 0, 4999, 0, 0, 0, 0]]), 5000))
        self.assertIsNone(season_end_ratio(seasons([]), 5000))


def write_campaign(root: Path):
    """IL above Baseline by the final window (0.8 against 0.5) but below it in the last season"""
    experiments = []
    for variant in ("baseline", "il"):
        name = f"balanced-s5000-{variant}"
        experiments.append({"name": name, "levels": {"environment": "balanced", "season": 5000,
                                                     "variant": variant}})
        for seed in range(1, 9):
            run = root / name / f"seed-{seed}"
            end = (0.8 if variant == "il" else 0.5) + 0.01 * seed
            write_run(run, seed=seed, season_length=5000, variant=variant, end_value=end)
            positive = 20 + seed if variant == "il" else 60 + seed
            table = pd.read_csv(run / "seasons.csv")
            table.loc[table.index[-1], ["positive_tokens", "negative_tokens"]] = [positive, 100 - positive]
            table.to_csv(run / "seasons.csv", index=False)
    factors = [{"name": "environment", "kind": "file", "levels": ["balanced"], "control": "balanced"},
               {"name": "season", "kind": "file", "levels": [5000], "control": 5000},
               {"name": "variant", "kind": "file", "levels": ["baseline", "il"],
                "control": "baseline"}]
    (root / "campaign.json").write_text(json.dumps({
        "design": {"factors": factors}, "experiments": experiments, "seeds": list(range(1, 9))}))


def analyze(*arguments):
    return subprocess.run([str(ANALYZE), *map(str, arguments)], capture_output=True, text=True,
                          timeout=300)


class DependenceOverEndValuesTest(unittest.TestCase):
    def test_either_end_value_and_a_range_of_seeds(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp) / "campaign"
            write_campaign(root)
            summary = Path(tmp) / "results" / "calibrated"
            done = analyze(root, "--out", summary, "--no-epochs")
            self.assertEqual(done.returncode, 0, done.stderr)
            rows = pd.read_csv(summary / "results.csv")
            il = rows[(rows.variant == "il") & (rows.seed == 3)].iloc[0]
            self.assertAlmostEqual(il["season_end_token_ratio"], 0.23)
            self.assertAlmostEqual(il["end_total_token_ratio"], 0.83)
            results = Path(tmp) / "results"
            window = analyze(results, "--dependence")
            self.assertEqual(window.returncode, 0, window.stderr)
            self.assertIn("| calibrated | ↑↑↑ / – / – |", window.stdout)
            season = analyze(results, "--dependence", "--end-value", "season_end_token_ratio")
            self.assertIn("| calibrated | ↓↓↓ / – / – |", season.stdout)
            self.assertIn("End value: season_end_token_ratio", season.stdout)
            # seeds 1-2: two end values a sample, the least a test takes
            few = analyze(results, "--dependence", "--seeds", "1-2")
            self.assertIn("seeds 1–2 of each folder", few.stdout)
            table = analyze(results, "--dependence", "--seeds", "1-1")
            self.assertIn("| calibrated | – / – / – |", table.stdout)
            for bad in (["--seeds", "3-1"], ["--seeds", "x"]):
                refused = analyze(results, "--dependence", *bad)
                self.assertEqual(refused.returncode, 2, bad)
                self.assertEqual(len(refused.stderr.strip().splitlines()), 1)
            self.assertEqual(analyze(root, "--seeds", "1-2").returncode, 2)


if __name__ == "__main__":
    unittest.main()
