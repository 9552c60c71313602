"""Committed summaries reproduce: a tiny real campaign (the real binary and plugin, a model
key as a factor), run twice into two folders and analysed with --out, gives the same
results.csv, table1.csv and report.md, byte for byte (issue 26: same seeds, same binary)."""

import os
import subprocess
import tempfile
import textwrap
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", REPO / "build" / "swarmsim"))
PYTHON = "/usr/bin/python3"

SPEC = """\
[campaign]
name = "tiny"
root = {root}
iterations = 4000
seeds = [1, 2]
[campaign.overrides]
gLogEpoch = 1000
gEndWindow = 2000
[experiments]
pattern = "config/gecco2017/{{environment}}-s{{season}}-{{variant}}.properties"
[experiments.factors]
environment = ["balanced"]
season = [0]
variant = ["baseline", "il"]
gLearningValue = ["token", "step"]
[experiments.control]
gLearningValue = "token"
"""


class ReproducibleSummaryTest(unittest.TestCase):
    def test_two_runs_of_a_campaign_give_the_same_summary_bytes(self):
        with tempfile.TemporaryDirectory(prefix="swarmsim-reproduce-") as folder:
            folder = Path(folder)
            spec = folder / "tiny.toml"
            spec.write_text(SPEC.format(root=f'"{REPO}"'))
            summaries = []
            for attempt in ("a", "b"):
                campaign_dir = folder / attempt / "campaign"
                run = subprocess.run([PYTHON, str(REPO / "tools" / "campaign"), "run", str(spec),
                                      "--dir", str(campaign_dir), "--jobs", "2",
                                      "--binary", str(BINARY)],
                                     capture_output=True, text=True, timeout=600)
                self.assertEqual(run.returncode, 0, run.stderr)
                out = folder / attempt / "summary"
                analyze = subprocess.run([PYTHON, str(REPO / "tools" / "analyze"),
                                          str(campaign_dir), "--out", str(out)],
                                         capture_output=True, text=True, timeout=600)
                self.assertEqual(analyze.returncode, 0, analyze.stderr)
                summaries.append(out)
            for name in ("results.csv", "table1.csv", "report.md", "comparisons.csv", "epochs.csv",
                         "tables/table5_gLearningValue_vs_control.md"):
                with self.subTest(name=name):
                    self.assertEqual((summaries[0] / name).read_bytes(),
                                     (summaries[1] / name).read_bytes())
            results = (summaries[0] / "results.csv").read_text().splitlines()
            self.assertEqual(len(results), 1 + 8)
            self.assertTrue(results[0].startswith(
                "experiment,environment,season,variant,gLearningValue,seed,status,excluded,"
                "end_total_token_ratio"))
            self.assertIn("state_hash", results[0])
            self.assertNotIn(str(folder), "\n".join(results))


if __name__ == "__main__":
    unittest.main()
