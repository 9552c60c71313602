#!/usr/bin/python3
"""tools/analyze over a declared design with an extra factor (a model key): GECCO tables per
level, the key's levels against its control, results.csv and table1.csv; truncated logs
excluded with the reason (issue 21 cause 13); the --dependence table from results.csv."""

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

# end values: IL well above Baseline with gLearningValue=token, equal to it with step
END_VALUES = {("baseline", "token"): 0.50, ("il", "token"): 0.80,
              ("baseline", "step"): 0.50, ("il", "step"): 0.50}


def write_design_campaign(root: Path, seeds=range(1, 9)):
    experiments = []
    for variant in ("baseline", "il"):
        for value in ("token", "step"):
            name = f"balanced-s0-{variant}.gLearningValue={value}"
            levels = {"environment": "balanced", "season": 0, "variant": variant,
                      "gLearningValue": value}
            experiments.append({"name": name, "levels": levels})
            for seed in seeds:
                end = END_VALUES[(variant, value)] + 0.01 * seed
                write_run(root / name / f"seed-{seed}", seed=seed, environment="balanced",
                          variant=variant, end_value=round(end, 6))
    factors = [{"name": "environment", "kind": "file", "levels": ["balanced"],
                "control": "balanced"},
               {"name": "season", "kind": "file", "levels": [0], "control": 0},
               {"name": "variant", "kind": "file", "levels": ["baseline", "il"],
                "control": "baseline"},
               {"name": "gLearningValue", "kind": "key", "levels": ["token", "step"],
                "control": "token"}]
    (root / "campaign.json").write_text(json.dumps({
        "design": {"factors": factors}, "experiments": experiments, "seeds": list(seeds)}))


def analyze(*arguments):
    return subprocess.run([str(ANALYZE), *map(str, arguments)], capture_output=True, text=True,
                          timeout=300)


def rows_of(path: Path) -> list[dict]:
    with path.open(newline="") as file:
        return list(csv.DictReader(file))


class DeclaredDesignTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.root = Path(cls.folder.name) / "campaign"
        write_design_campaign(cls.root)
        # seed 8 of one experiment lost its last epoch row (cut on a row boundary)
        cls.cut = cls.root / "balanced-s0-il.gLearningValue=step" / "seed-8"
        epochs = (cls.cut / "epochs.csv").read_text().splitlines()
        (cls.cut / "epochs.csv").write_text("\n".join(epochs[:-1]) + "\n")
        with (cls.cut / "config.properties").open("a") as file:
            file.write("gLogEpoch = 5000\n")
        cls.out = Path(cls.folder.name) / "summary"
        cls.result = analyze(cls.root, "--out", cls.out, "--no-epochs")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_exit_code(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("31 of 32 runs used", self.result.stdout)
        self.assertFalse((self.out / "epochs.csv").exists())  # --no-epochs

    def test_results_csv_has_every_factor_and_result(self):
        rows = rows_of(self.out / "results.csv")
        self.assertEqual(list(rows[0])[:7], ["experiment", "environment", "season", "variant",
                                             "gLearningValue", "seed", "status"])
        self.assertEqual(len(rows), 32)
        self.assertIn("lives", rows[0])  # another run.json result
        cut = [r for r in rows if r["excluded"]]
        self.assertEqual(len(cut), 1)
        self.assertEqual((cut[0]["gLearningValue"], cut[0]["seed"]), ("step", "8"))
        self.assertIn("epochs.csv has 3 row(s), 4 expected", cut[0]["excluded"])
        text = (self.out / "results.csv").read_text()
        self.assertNotIn(str(self.root), text)
        report = (self.out / "report.md").read_text()
        self.assertIn("epochs.csv has 3 row(s), 4 expected", report)
        self.assertIn("| gLearningValue | model key (--set) | token, step | token |", report)

    def test_gecco_tables_per_level_and_the_key_against_its_control(self):
        tables = sorted(p.name for p in (self.out / "tables").glob("*.md"))
        self.assertIn("table1_medians_vs_baseline.gLearningValue=step.md", tables)
        self.assertIn("table1_medians_vs_baseline.gLearningValue=token.md", tables)
        self.assertIn("table5_gLearningValue_vs_control.md", tables)
        control = (self.out / "tables" / "table5_gLearningValue_vs_control.md").read_text()
        # IL with step ends lower than IL with token (0.50 + s/100 against 0.80 + s/100)
        il_row = next(line for line in control.splitlines() if "| IL |" in line)
        self.assertIn("↓↓↓", il_row)
        comparisons = rows_of(self.out / "comparisons.csv")
        record = next(r for r in comparisons if r["table"] == "5" and "variant = il" in r["group"])
        self.assertEqual((record["a"], record["b"]),
                         ("gLearningValue = step", "gLearningValue = token"))
        self.assertEqual(float(record["vargha_delaney_a"]), 0.0)

    def test_table1_csv_per_key_level(self):
        rows = rows_of(self.out / "table1.csv")
        il = {r["gLearningValue"]: r for r in rows if r["variant"] == "il"}
        self.assertEqual(il["token"]["arrow"], "↑↑↑")
        self.assertEqual(float(il["token"]["vargha_delaney_a"]), 1.0)
        self.assertEqual(il["step"]["arrow"], "↔")
        self.assertEqual(il["step"]["n"], "7")
        self.assertEqual(rows_of(self.out / "table1.csv")[0]["environment"], "balanced")

    def test_dependence_table_from_results_folders(self):
        results = Path(self.folder.name) / "results"
        for name in ("sensitivity-x", "shipped"):
            (results / name).mkdir(parents=True)
            (results / name / "results.csv").write_bytes((self.out / "results.csv").read_bytes())
        result = analyze(results, "--dependence")
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.splitlines()
        self.assertEqual(lines[0], "| results | balanced static |")
        self.assertEqual(lines[2], "| shipped (gLearningValue = token) | ↑↑↑ / – / – |")
        self.assertEqual(lines[3], "| shipped (gLearningValue = step) | ↔ / – / – |")
        self.assertTrue(lines[4].startswith("| sensitivity-x (gLearningValue = token)"))
        written = analyze(results, "--dependence", "--out", results / "table.md")
        self.assertEqual(written.returncode, 0, written.stderr)
        self.assertEqual((results / "table.md").read_text(), result.stdout)


class GappedEpochsTest(unittest.TestCase):
    def test_a_gap_in_the_epochs_excludes_the_run(self):
        with tempfile.TemporaryDirectory() as folder:
            root = Path(folder) / "campaign"
            write_design_campaign(root, seeds=range(1, 3))
            run = root / "balanced-s0-il.gLearningValue=token" / "seed-1"
            lines = (run / "epochs.csv").read_text().splitlines()
            (run / "epochs.csv").write_text("\n".join(lines[:2] + lines[3:]) + "\n")
            result = analyze(root)
            self.assertEqual(result.returncode, 0, result.stderr)
            rows = rows_of(root / "analysis" / "results.csv")
            self.assertIn("factor_season", (root / "analysis" / "epochs.csv").read_text())
            [cut] = [r for r in rows if r["excluded"]]
            self.assertIn("epochs are not 1..3 in order (row 2 breaks the sequence)",
                          cut["excluded"])


if __name__ == "__main__":
    unittest.main()
