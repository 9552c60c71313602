#!/usr/bin/python3
"""End-to-end tests of tools/analyze on a miniature campaign, and of the p − n series."""

import csv
from pathlib import Path
import subprocess
import sys
import tempfile
import unittest

import pandas as pd

HERE = Path(__file__).resolve().parent
ANALYZE = HERE.parents[1] / "tools" / "analyze"
sys.path[:0] = [str(HERE.parents[1] / "tools"), str(HERE / "data")]
from fixture_campaign import write_campaign, write_run  # noqa: E402
from swarmsim_analysis.figures import run_season_series  # noqa: E402


# the script itself, so its #!/usr/bin/python3 line is tested too
def analyze(*arguments):
    return subprocess.run([str(ANALYZE), *map(str, arguments)], capture_output=True, text=True,
                          timeout=300)


class MiniatureCampaignTest(unittest.TestCase):
    # 2 seeds of a few experiments, one failed run, one folder without run.json, one odd name
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.root = Path(cls.folder.name) / "campaign"
        write_campaign(cls.root, {
            "scarce-s5000-baseline": [(1, 0.6), (2, 0.62)],
            "scarce-s5000-evo": [(1, 0.8), (2, 0.85), (3, 0.5, "failed")],
            "balanced-s0-il": [(1, 0.7), (2, None)]}, iterations=20000)
        (cls.root / "balanced-s0-il" / "seed-3").mkdir()
        write_run(cls.root / "pilot" / "seed-1", seed=1)
        # the default output folder: CAMPAIGN/analysis
        cls.out = cls.root / "analysis"
        cls.result = analyze(cls.root)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_exit_code_and_summary(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("7 of 9 runs used", self.result.stdout)

    def test_every_table_and_figure_is_written(self):
        names = ["results.csv", "epochs.csv", "comparisons.csv", "report.md",
                 "tables/tables.tex"]
        for slug in ("table1_medians_vs_baseline", "table2_environments",
                     "table3_season_lengths", "table4_variants"):
            names += [f"tables/{slug}.md", f"tables/{slug}.tex"]
        for stem in ("p_minus_n_s5000", "p_minus_n_s15000", "end_values_boxplots",
                     "end_values_other_experiments"):
            names += [f"figures/{stem}.png", f"figures/{stem}.pdf"]
        for name in names:
            path = self.out / name
            self.assertTrue(path.is_file() and path.stat().st_size > 0, name)
        self.assertEqual((self.out / "figures" / "p_minus_n_s5000.png").read_bytes()[:4],
                         b"\x89PNG")
        self.assertEqual((self.out / "figures" / "end_values_boxplots.pdf").read_bytes()[:4],
                         b"%PDF")

    def test_results_has_one_row_per_run_folder(self):
        with (self.out / "results.csv").open() as file:
            rows = list(csv.DictReader(file))
        self.assertEqual(len(rows), 9)
        by_run = {(row["experiment"], row["seed"]): row for row in rows}
        self.assertEqual(by_run[("scarce-s5000-evo", "2")]["end_total_token_ratio"], "0.85")
        self.assertEqual(by_run[("scarce-s5000-evo", "2")]["season_length"], "5000")
        self.assertEqual(by_run[("scarce-s5000-evo", "3")]["status"], "failed")
        self.assertEqual(by_run[("balanced-s0-il", "2")]["end_total_token_ratio"], "")
        self.assertEqual(by_run[("balanced-s0-il", "3")]["status"], "missing")
        self.assertEqual(by_run[("pilot", "1")]["environment"], "")

    def test_long_epochs_holds_every_used_run(self):
        epochs = pd.read_csv(self.out / "epochs.csv")
        self.assertEqual(list(epochs.columns[:5]),
                         ["experiment", "environment", "season_length", "variant", "seed"])
        self.assertEqual(len(epochs), 7 * 4)  # 7 used runs × 4 epochs of 5000 iterations
        evo = epochs[epochs["experiment"] == "scarce-s5000-evo"]
        self.assertEqual(sorted(evo["seed"].unique()), [1, 2])
        # undefined cells stay empty (NaN), never 0
        self.assertTrue(epochs["mean_initial_multiplier_1"].isna().all())

    def test_report_lists_runs_exclusions_and_figures(self):
        report = (self.out / "report.md").read_text()
        self.assertIn("| scarce-s5000-evo | 3 | 2 | 2 | 1 | 1-2 |", report)
        self.assertIn("`scarce-s5000-evo/seed-3` (failed): failed: robot exploded", report)
        self.assertIn("`balanced-s0-il/seed-3` (missing): no run.json", report)
        self.assertIn("`balanced-s0-il/seed-2`: results.end_total_token_ratio is null", report)
        self.assertIn("experiment 'pilot' is not named", report)
        self.assertIn("- 33 experiment(s) of the design have no folder: `scarce-s0-baseline`",
                      report)
        self.assertIn("- `scarce-s5000-baseline` has no folder for seed(s) 3, which", report)
        for number in (1, 2, 3, 4):
            self.assertIn(f"**Table {number}.", report)
        # two runs per experiment: the p-values are flagged as unreliable
        self.assertIn("- **small samples**: 4 experiment(s) have fewer than 10 runs with an end "
                      "value (the fewest: 1)", report)
        self.assertIn("where the exact rank test gives 0.1. Below\n  10 runs", report)
        self.assertIn("![p_minus_n_s5000](figures/p_minus_n_s5000.png)", report)
        self.assertIn("Levene's test\n(centred on the **mean**", report)
        # a cell that cannot be computed says so, and why
        self.assertIn("no runs of scarce-s5000-il", report)
        # 2 seeds against 2: Kruskal–Wallis (too few values for Shapiro–Wilk) and no arrow
        self.assertIn("0.825 ↔ · 0.121 KW =", report)


class BadInputTest(unittest.TestCase):
    def test_not_a_campaign(self):
        with tempfile.TemporaryDirectory() as folder:
            result = analyze(folder)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("not a campaign folder", result.stderr)

    def test_malformed_csv(self):
        with tempfile.TemporaryDirectory() as folder:
            root = Path(folder)
            write_campaign(root, {"scarce-s0-il": [(1, 0.7)]}, iterations=10000)
            (root / "scarce-s0-il" / "seed-1" / "epochs.csv").write_text("iteration,epoch\n1,2\n")
            result = analyze(root, "--out", root / "out")
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)
        self.assertIn("epochs.csv:1: header lacks column(s) season", result.stderr)


class SampleSizeWarningTest(unittest.TestCase):
    # ten runs in each experiment: no warning of small samples
    def test_no_warning_from_ten_runs_up(self):
        with tempfile.TemporaryDirectory() as folder:
            root = Path(folder) / "campaign"
            write_campaign(root, {
                "scarce-s5000-baseline": [(seed, 0.5 + 0.01 * seed) for seed in range(1, 11)],
                "scarce-s5000-evo": [(seed, 0.7 + 0.01 * seed) for seed in range(1, 11)]})
            result = analyze(root, "--out", root / "out")
            self.assertEqual(result.returncode, 0, result.stderr)
            report = (root / "out" / "report.md").read_text()
        self.assertNotIn("**small samples**", report)


class SeasonSeriesTest(unittest.TestCase):
    # seasons 0..3, positive types 0,1,0,1; each pair is pooled: (30+10 - 10-30) / 80 = 0
    def test_pairs_pool_both_colourings(self):
        seasons = pd.DataFrame({
            "season": [0, 1, 2, 3], "start_iteration": [0, 10, 20, 30],
            "end_iteration": [10, 20, 30, 40], "positive_type": [0, 1, 0, 1],
            "positive_tokens": [30, 10, 60, 20], "negative_tokens": [10, 30, 0, 20],
            "normalised_p_minus_n": [0.5, -0.5, 1.0, 0.0]})
        per_season, per_cycle = run_season_series(seasons, 2)
        self.assertEqual(list(per_season["iteration"]), [5, 15, 25, 35])
        self.assertEqual(list(per_cycle["iteration"]), [10, 30])
        self.assertEqual(list(per_cycle["value"]), [0.0, (80 - 20) / 100])

    def test_incomplete_last_cycle_is_dropped(self):
        seasons = pd.DataFrame({
            "season": [0, 1, 2], "start_iteration": [0, 10, 20], "end_iteration": [10, 20, 30],
            "positive_type": [0, 1, 0], "positive_tokens": [3, 1, 5],
            "negative_tokens": [1, 3, 0], "normalised_p_minus_n": [0.5, -0.5, 1.0]})
        _, per_cycle = run_season_series(seasons, 2)
        self.assertEqual(len(per_cycle), 1)

    # a run of 20,000 iterations with seasons of 15,000: its second season is 5,000 long, so
    # the pair is not a full cycle (pooled, it would weigh season 0 three times as much)
    def test_cycle_with_a_cut_short_season_is_dropped(self):
        seasons = pd.DataFrame({
            "season": [0, 1], "start_iteration": [0, 15000], "end_iteration": [14999, 19999],
            "positive_type": [0, 1], "positive_tokens": [8894, 3462],
            "negative_tokens": [7391, 2852], "normalised_p_minus_n": [0.0923, 0.0966]})
        per_season, per_cycle = run_season_series(seasons, 2)
        self.assertEqual(len(per_season), 2)
        self.assertEqual(len(per_cycle), 0)


if __name__ == "__main__":
    unittest.main()
