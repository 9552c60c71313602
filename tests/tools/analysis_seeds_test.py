#!/usr/bin/python3
"""A run folder of a seed its campaign.json does not declare (left by an earlier spec of the
same campaign) is listed in results.csv with the reason, and left out of the statistics."""

import csv
import json
from pathlib import Path
import subprocess
import sys
import tempfile
import unittest

HERE = Path(__file__).resolve().parent
ANALYZE = HERE.parents[1] / "tools" / "analyze"
sys.path[:0] = [str(HERE.parents[1] / "tools"), str(HERE / "data")]
from fixture_campaign import write_run  # noqa: E402


class UndeclaredSeedTest(unittest.TestCase):
    def test_a_seed_outside_the_campaigns_seeds_is_listed_not_used(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp) / "campaign"
            experiments = []
            for variant in ("baseline", "il"):
                name = f"balanced-s0-{variant}"
                experiments.append({"name": name, "levels": {
                    "environment": "balanced", "season": 0, "variant": variant}})
                for seed in (1, 2, 3):
                    write_run(root / name / f"seed-{seed}", seed=seed, variant=variant,
                              end_value=0.5 + 0.1 * seed)
            factors = [{"name": "environment", "kind": "file", "levels": ["balanced"],
                        "control": "balanced"},
                       {"name": "season", "kind": "file", "levels": [0], "control": 0},
                       {"name": "variant", "kind": "file", "levels": ["baseline", "il"],
                        "control": "baseline"}]
            (root / "campaign.json").write_text(json.dumps(
                {"design": {"factors": factors}, "experiments": experiments, "seeds": [1, 2]}))
            out = Path(tmp) / "summary"
            done = subprocess.run([str(ANALYZE), str(root), "--out", str(out), "--no-epochs"],
                                  capture_output=True, text=True, timeout=300)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("4 of 6 runs used", done.stdout)
            with (out / "results.csv").open(newline="") as file:
                rows = list(csv.DictReader(file))
            third = [row for row in rows if row["seed"] == "3"]
            self.assertEqual(len(third), 2)
            for row in third:
                self.assertIn("seed 3 is not among the seeds campaign.json declares",
                              row["excluded"])
            self.assertTrue(all(not row["excluded"] for row in rows if row["seed"] != "3"))


if __name__ == "__main__":
    unittest.main()
