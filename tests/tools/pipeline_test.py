"""The whole study pipeline in miniature, with the real binary and plugin: the mini campaign
(prj/gecco2017/mini.toml: 2 environments x 2 season lengths x 2 variants, 2 seeds, 10000
iterations) run by tools/campaign, then tools/analyze producing every table and figure."""

import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", REPO / "build" / "swarmsim"))


class MiniStudyPipelineTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = Path(tempfile.mkdtemp(prefix="swarmsim-pipeline-"))
        cls.campaign = cls.work / "campaign"
        run = subprocess.run(
            ["/usr/bin/python3", str(REPO / "tools" / "campaign"), "run",
             str(REPO / "prj" / "gecco2017" / "mini.toml"), "--dir", str(cls.campaign),
             "--jobs", "2", "--binary", str(BINARY)],
            capture_output=True, text=True, timeout=1200)
        cls.campaignOutput = run.stdout + run.stderr
        cls.campaignCode = run.returncode
        analyze = subprocess.run(
            ["/usr/bin/python3", str(REPO / "tools" / "analyze"), str(cls.campaign)],
            capture_output=True, text=True, timeout=600)
        cls.analyzeOutput = analyze.stdout + analyze.stderr
        cls.analyzeCode = analyze.returncode
        cls.analysis = cls.campaign / "analysis"

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def test_every_run_completes(self):
        self.assertEqual(self.campaignCode, 0, self.campaignOutput)
        runs = sorted(self.campaign.glob("*/seed-*/run.json"))
        self.assertEqual(len(runs), 16)
        for path in runs:
            record = json.loads(path.read_text())
            self.assertEqual(record["status"], "complete", path)
            self.assertEqual(record["iterations"], 10000)
            ratio = record["results"]["end_total_token_ratio"]
            self.assertTrue(ratio is None or 0 <= ratio <= 1, (path, ratio))
            rows = list(csv.DictReader(open(path.parent / "epochs.csv")))
            self.assertEqual([int(r["epoch"]) for r in rows], [1, 2, 3, 4])

    def test_results_table_has_one_row_per_run(self):
        self.assertEqual(self.analyzeCode, 0, self.analyzeOutput)
        rows = list(csv.DictReader(open(self.analysis / "results.csv")))
        self.assertEqual(len(rows), 16)
        self.assertEqual({r["variant"] for r in rows}, {"baseline", "evo_il"})
        self.assertEqual({r["environment"] for r in rows}, {"scarce", "abundant"})

    def test_all_four_tables_in_markdown_and_latex(self):
        self.assertEqual(self.analyzeCode, 0, self.analyzeOutput)
        tables = sorted(p.stem for p in (self.analysis / "tables").glob("table*.md"))
        self.assertEqual(len(tables), 4, tables)
        for stem in tables:
            md = (self.analysis / "tables" / f"{stem}.md").read_text()
            tex = (self.analysis / "tables" / f"{stem}.tex").read_text()
            self.assertIn("|", md)
            self.assertIn("\\toprule", tex)
            self.assertIn("\\bottomrule", tex)
            self.assertEqual(tex.count("{"), tex.count("}"), stem)

    def test_figures_are_real_png_and_pdf(self):
        self.assertEqual(self.analyzeCode, 0, self.analyzeOutput)
        figures = self.analysis / "figures"
        for name in ["p_minus_n_s5000", "end_values_boxplots"]:
            png = (figures / f"{name}.png").read_bytes()
            pdf = (figures / f"{name}.pdf").read_bytes()
            self.assertTrue(png.startswith(b"\x89PNG\r\n\x1a\n"), name)
            self.assertTrue(pdf.startswith(b"%PDF"), name)
            self.assertGreater(len(png), 10000, name)

    def test_report_shows_tables_and_figures(self):
        report = (self.analysis / "report.md").read_text()
        for part in ["## Table 1", "## Table 4", "figures/p_minus_n_s5000.png",
                     "figures/end_values_boxplots.png"]:
            self.assertIn(part, report)


if __name__ == "__main__":
    unittest.main()
