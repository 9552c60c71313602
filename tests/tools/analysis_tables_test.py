#!/usr/bin/python3
"""Tests of the four tables: which samples are compared, n/a reasons, Markdown and LaTeX."""

from pathlib import Path
import re
import sys
import tempfile
import unittest

import numpy as np
from scipy import stats as scipy_stats

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "tools"), str(HERE / "data")]
from fixture_campaign import write_campaign  # noqa: E402
from swarmsim_analysis.campaign import load_campaign  # noqa: E402
from swarmsim_analysis.render import table_latex, table_markdown  # noqa: E402
from swarmsim_analysis.tables import median_table, pairwise_table  # noqa: E402

# end values per experiment: EVO clearly above Baseline, IL indistinguishable from it
SEEDS = range(1, 11)
BASELINE = [0.50, 0.52, 0.55, 0.47, 0.51, 0.49, 0.53, 0.48, 0.54, 0.50]
EVO = [0.90, 0.88, 0.93, 0.86, 0.91, 0.89, 0.92, 0.87, 0.94, 0.85]
IL = [0.51, 0.49, 0.54, 0.48, 0.52, 0.50, 0.55, 0.47, 0.53, 0.46]


def runs(values):
    return [(seed, value) for seed, value in zip(SEEDS, values)]


class TablesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        root = Path(cls.folder.name)
        write_campaign(root, {
            "scarce-s5000-baseline": runs(BASELINE), "scarce-s5000-evo": runs(EVO),
            "scarce-s5000-il": runs(IL), "balanced-s5000-evo": runs(BASELINE),
            # one end value only: too few for a test
            "abundant-s5000-evo": [(1, 0.7)]}, iterations=10000)
        cls.campaign = load_campaign(root)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def row(self, table, *labels):
        for row in table.rows:
            if [cell.label for cell in row[:len(labels)]] == list(labels):
                return row
        self.fail(f"no row {labels}")

    def test_table1_arrow_against_baseline(self):
        table = median_table(self.campaign)
        self.assertEqual(table.header, ["Environment", "Season", "Baseline", "IL", "EVO", "EVO+IL"])
        self.assertEqual(len(table.rows), 9)  # 3 environments × 3 season lengths
        row = self.row(table, "scarce", "S=5000")
        baseline, il, evo, evo_il = row[2:]
        self.assertAlmostEqual(baseline.median, float(np.median(BASELINE)))
        self.assertAlmostEqual(evo.median, float(np.median(EVO)))
        # EVO beats every Baseline run: A = 1, large, and the p-value scipy gives directly
        self.assertEqual(evo.comparison.a_measure, 1.0)
        self.assertEqual(evo.comparison.arrow, "↑↑↑")
        self.assertEqual(evo.comparison.direction, ">")
        expected = {"ANOVA": scipy_stats.f_oneway, "Welch": lambda a, b: scipy_stats.ttest_ind(
            a, b, equal_var=False), "Kruskal-Wallis": scipy_stats.kruskal}[evo.comparison.test]
        self.assertAlmostEqual(evo.comparison.p_value, expected(EVO, BASELINE).pvalue)
        self.assertEqual(il.comparison.arrow, "↔")
        self.assertEqual(il.comparison.direction, "=")
        self.assertEqual(evo_il.unavailable, "no runs of scarce-s5000-evo_il")

    def test_table1_median_without_baseline(self):
        row = self.row(median_table(self.campaign), "balanced", "S=5000")
        evo = row[4]
        self.assertAlmostEqual(evo.median, float(np.median(BASELINE)))
        self.assertIsNone(evo.comparison)
        self.assertEqual(evo.unavailable, "no runs of balanced-s5000-baseline")

    def test_table2_compares_environments_row_against_column(self):
        table = pairwise_table(self.campaign, 2)
        self.assertEqual(table.header[3:], ["balanced", "abundant"])
        row = self.row(table, "EVO", "S=5000", "scarce")
        scarce_vs_balanced, scarce_vs_abundant = row[3:]
        self.assertEqual(scarce_vs_balanced.comparison.arrow, "↑↑↑")
        self.assertAlmostEqual(scarce_vs_balanced.comparison.median_a, float(np.median(EVO)))
        self.assertEqual(scarce_vs_abundant.unavailable,
                         "abundant-s5000-evo has 1 end value; a test needs 2 per sample")
        lower = self.row(table, "EVO", "S=5000", "balanced")
        self.assertTrue(lower[3].blank)

    def test_table3_and_table4_shapes(self):
        seasons = pairwise_table(self.campaign, 3)
        self.assertEqual(seasons.header[3:], ["S=5000", "S=15000"])
        self.assertEqual(len(seasons.rows), 4 * 3 * 2)
        variants = pairwise_table(self.campaign, 4)
        self.assertEqual(variants.header[3:], ["IL", "EVO", "EVO+IL"])
        self.assertEqual(len(variants.rows), 3 * 3 * 3)
        row = self.row(variants, "scarce", "S=5000", "Baseline")
        self.assertEqual(row[4].comparison.arrow, "↓↓↓")  # Baseline against EVO
        self.assertEqual(row[4].comparison.direction, "<")

    def test_markdown_bolds_significant_p_and_explains_na(self):
        text = table_markdown(median_table(self.campaign))
        # labels repeat only when they change: the first S=5000 row is scarce's
        line = next(line for line in text.splitlines() if "| S=5000 |" in line)
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        self.assertRegex(cells[4], r"^0\.895 ↑↑↑ · \*\*[0-9.e-]+\*\* (ANOVA|Welch|KW) >$")
        self.assertRegex(cells[3], r"^0\.505 ↔ · [0-9.]+ (ANOVA|Welch|KW) =$")
        self.assertNotIn("**", cells[3])
        number = re.search(r"n/a \[(\d+)\]", cells[5])[1]
        self.assertIn(f"[{number}] no runs of scarce-s5000-evo_il", text)

    def test_latex_is_booktabs_and_balanced(self):
        for table in [median_table(self.campaign)] + [pairwise_table(self.campaign, n)
                                                       for n in (2, 3, 4)]:
            text = table_latex(table)
            for command in (r"\toprule", r"\midrule", r"\bottomrule", r"\begin{tabular}"):
                self.assertIn(command, text)
            self.assertEqual(text.count("{"), text.count("}"), table.slug)
            self.assertEqual(text.count("$") % 2, 0, table.slug)
            self.assertNotIn("↑", text)
            self.assertNotIn("evo_il", text)  # underscores are escaped
            # every body row has one cell per header column
            body = text.split(r"\midrule", 1)[1].split(r"\bottomrule")[0]
            for line in body.splitlines():
                if line.endswith(r"\\") and not line.startswith(r"\midrule"):
                    cells = re.sub(r"\\shortstack\{.*?\}", "x", line).count("&") + 1
                    self.assertEqual(cells, len(table.header), line)
        self.assertIn(r"\textbf{", table_latex(median_table(self.campaign)))
        self.assertIn(r"$\uparrow\uparrow\uparrow$", table_latex(median_table(self.campaign)))


if __name__ == "__main__":
    unittest.main()
