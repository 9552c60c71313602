#!/usr/bin/python3
"""Tests of reading campaign folders: run status, exclusions, experiment names, bad input."""

import json
from pathlib import Path
import sys
import tempfile
import unittest

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "tools"), str(HERE / "data")]
from fixture_campaign import write_campaign, write_run  # noqa: E402
from swarmsim_analysis import report  # noqa: E402
from swarmsim_analysis.campaign import load_campaign  # noqa: E402
from swarmsim_analysis.gecco2017 import Factors, parse_experiment_name  # noqa: E402
from swarmsim_analysis.logs import InputError, read_epochs, read_properties  # noqa: E402


class ExperimentNameTest(unittest.TestCase):
    def test_study_names(self):
        self.assertEqual(parse_experiment_name("scarce-s5000-evo_il"),
                         Factors("scarce", 5000, "evo_il"))
        self.assertEqual(parse_experiment_name("abundant-s0-baseline"),
                         Factors("abundant", 0, "baseline"))

    def test_new_environment_is_accepted(self):
        self.assertEqual(parse_experiment_name("rich-s100-il"), Factors("rich", 100, "il"))

    def test_other_names_are_not_factorial(self):
        for name in ("scarce-5000-il", "scarce-s5000-lamarck", "pilot", "scarce-s-il"):
            self.assertIsNone(parse_experiment_name(name), name)


class CampaignTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.root = Path(self.folder.name)

    def tearDown(self):
        self.folder.cleanup()

    def test_statuses_and_exclusions(self):
        write_campaign(self.root, {
            "scarce-s0-il": [(1, 0.8), (2, None), (3, 0.5, "failed"), (4, 0.5, "running")]})
        (self.root / "scarce-s0-il" / "seed-5").mkdir()
        campaign = load_campaign(self.root)
        runs = {run.seed: run for run in campaign.runs}
        self.assertEqual(sorted(runs), [1, 2, 3, 4, 5])
        self.assertTrue(runs[1].has_end_value)
        self.assertEqual(runs[1].end_value, 0.8)
        # a null end value: the run is used, but has no end value for the tests
        self.assertTrue(runs[2].included)
        self.assertFalse(runs[2].has_end_value)
        self.assertEqual(runs[3].exclusion, "failed: robot exploded")
        self.assertEqual(runs[4].exclusion, "still running")
        self.assertEqual(runs[5].status, "missing")
        self.assertFalse(runs[5].included)
        self.assertEqual(campaign.end_values(Factors("scarce", 0, "il")), [0.8])
        self.assertIsNone(campaign.end_values(Factors("scarce", 0, "evo")))

    def test_complete_run_without_logs_is_excluded(self):
        write_campaign(self.root, {"balanced-s0-evo": [(1, 0.7), (2, 0.6)]})
        (self.root / "balanced-s0-evo" / "seed-2" / "seasons.csv").unlink()
        campaign = load_campaign(self.root)
        excluded = [run for run in campaign.runs if not run.included]
        self.assertEqual([(run.seed, run.exclusion) for run in excluded],
                         [(2, "complete, but seasons.csv missing")])

    def test_run_shorter_than_one_epoch_needs_no_epochs_csv(self):
        write_campaign(self.root, {"balanced-s0-evo": [(1, 0.7), (2, 0.6)]}, iterations=3000)
        for seed in (1, 2):
            run_dir = self.root / "balanced-s0-evo" / f"seed-{seed}"
            (run_dir / "epochs.csv").unlink()
        # only seed 1 says its logging epoch is longer than the run
        config = self.root / "balanced-s0-evo" / "seed-1" / "config.properties"
        config.write_text(config.read_text() + "gLogEpoch = 5000\n")
        campaign = load_campaign(self.root)
        short, unexplained = campaign.runs
        self.assertTrue(short.included)
        self.assertEqual(len(short.epochs), 0)
        self.assertIn("balanced-s0-evo/seed-1: 3000 iterations are less than one logging epoch "
                      "(5000), so it has no epochs.csv rows", campaign.notes)
        self.assertEqual(unexplained.exclusion, "complete, but epochs.csv missing")

    def test_missing_end_value_key_is_excluded(self):
        write_campaign(self.root, {"balanced-s0-evo": [(1, 0.7)]})
        path = self.root / "balanced-s0-evo" / "seed-1" / "run.json"
        info = json.loads(path.read_text())
        del info["results"]["end_total_token_ratio"]
        path.write_text(json.dumps(info))
        (run,) = load_campaign(self.root).runs
        self.assertIn("no results.end_total_token_ratio", run.exclusion)

    def test_odd_names_and_stray_folders_are_noted(self):
        write_run(self.root / "pilot" / "seed-1", seed=1)
        (self.root / "notes").mkdir()
        campaign = load_campaign(self.root)
        self.assertIsNone(campaign.runs[0].factors)
        self.assertTrue(any("'pilot' is not named" in note for note in campaign.notes))
        self.assertTrue(any("'notes' holds no seed-<n>" in note for note in campaign.notes))

    def test_configuration_that_contradicts_the_name_is_noted(self):
        write_run(self.root / "scarce-s5000-il" / "seed-1", seed=1, environment="balanced",
                  season_length=5000, variant="il")
        notes = load_campaign(self.root).notes
        self.assertIn("scarce-s5000-il: config.properties has gTokenCount = 625, the name "
                      "implies 300", notes)

    def test_levels_cover_the_design_and_extras(self):
        write_campaign(self.root, {"rich-s100-il": [(1, 0.7)]})
        campaign = load_campaign(self.root)
        self.assertEqual(campaign.levels("environment"), ["scarce", "balanced", "abundant", "rich"])
        self.assertEqual(campaign.levels("season_length"), [0, 100, 5000, 15000])

    def test_a_campaign_json_is_the_design(self):
        # the levels and the missing experiments are those of the campaign that was run
        write_campaign(self.root, {"scarce-s0-il": [(1, 0.7)], "scarce-s0-evo": [(1, 0.6)]})
        (self.root / "campaign.json").write_text(json.dumps({"seeds": [1, 2], "experiments": [
            {"name": "scarce-s0-il"}, {"name": "scarce-s0-evo"}, {"name": "scarce-s5000-evo"}]}))
        campaign = load_campaign(self.root)
        self.assertEqual(campaign.levels("environment"), ["scarce"])
        self.assertEqual(campaign.levels("season_length"), [0, 5000])
        self.assertEqual(campaign.levels("variant"), ["il", "evo"])
        self.assertEqual(campaign.planned, ["scarce-s0-il", "scarce-s0-evo", "scarce-s5000-evo"])
        self.assertEqual(campaign.planned_seeds, [1, 2])
        # the report names what the campaign lacks: an experiment, and seed 2 of both others
        missing = report._missing(campaign)
        self.assertIn("1 experiment(s) of the design have no folder: `scarce-s5000-evo`", missing)
        self.assertIn("`scarce-s0-il` has no folder for seed(s) 2, which the campaign has",
                      missing)

    def test_the_end_window_is_the_runs_own(self):
        write_campaign(self.root, {"scarce-s0-il": [(1, 0.7), (2, 0.6)]})
        for seed in (1, 2):
            config = self.root / "scarce-s0-il" / f"seed-{seed}" / "config.properties"
            text = config.read_text() if config.exists() else ""
            config.write_text(text + "gEndWindow = 1000\n")
        self.assertEqual(load_campaign(self.root).end_window_text(), "the final 1,000 iterations")

    def test_skipped_output_folder_is_not_read(self):
        write_campaign(self.root, {"balanced-s0-evo": [(1, 0.7)]})
        write_run(self.root / "analysis" / "seed-1", seed=1)
        campaign = load_campaign(self.root, skip=[self.root / "analysis"])
        self.assertEqual(campaign.experiments(), ["balanced-s0-evo"])


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.root = Path(self.folder.name)
        write_campaign(self.root, {"balanced-s0-evo": [(1, 0.7)]})
        self.run_dir = self.root / "balanced-s0-evo" / "seed-1"

    def tearDown(self):
        self.folder.cleanup()

    def assert_input_error(self, fragment):
        with self.assertRaises(InputError) as caught:
            load_campaign(self.root)
        message = str(caught.exception)
        self.assertIn(fragment, message)
        self.assertNotIn("\n", message)

    def test_folder_without_runs_is_not_a_campaign(self):
        with tempfile.TemporaryDirectory() as empty:
            with self.assertRaises(InputError) as caught:
                load_campaign(Path(empty))
        self.assertIn("not a campaign folder", str(caught.exception))

    def test_non_numeric_cell_names_file_line_and_column(self):
        path = self.run_dir / "epochs.csv"
        lines = path.read_text().splitlines()
        cells = lines[2].split(",")
        cells[9] = "lots"
        lines[2] = ",".join(cells)
        path.write_text("\n".join(lines) + "\n")
        self.assert_input_error("epochs.csv:3: column 'mean_delta_e': 'lots' is not a finite number")

    def test_short_row(self):
        path = self.run_dir / "seasons.csv"
        path.write_text(path.read_text() + "7,1,2\n")
        self.assert_input_error("seasons.csv:3: row has 3 cells, the header has 7")

    def test_long_row(self):
        path = self.run_dir / "seasons.csv"
        path.write_text(path.read_text() + "7,1,2,0,1,1,0,99,99\n")
        self.assert_input_error("seasons.csv:3: row has 9 cells, the header has 7")

    def test_missing_column(self):
        path = self.run_dir / "seasons.csv"
        text = path.read_text().replace("normalised_p_minus_n", "p_minus_n")
        path.write_text(text)
        self.assert_input_error("seasons.csv:1: header lacks column(s) normalised_p_minus_n")

    def test_empty_csv(self):
        (self.run_dir / "epochs.csv").write_text("")
        self.assert_input_error("epochs.csv: empty file")

    def test_a_number_that_is_not_finite_in_run_json(self):
        path = self.run_dir / "run.json"
        document = json.loads(path.read_text())
        document["results"]["end_total_token_ratio"] = float("nan")
        path.write_text(json.dumps(document))
        self.assert_input_error("results.end_total_token_ratio is nan, expected a finite number")

    def test_malformed_run_json(self):
        (self.run_dir / "run.json").write_text('{"status": "complete",')
        self.assert_input_error("run.json:1: malformed JSON")

    def test_unknown_status(self):
        (self.run_dir / "run.json").write_text('{"status": "done"}')
        self.assert_input_error("'status' is 'done'")

    def test_empty_cells_are_undefined_not_zero(self):
        epochs = read_epochs(self.run_dir / "epochs.csv")
        self.assertTrue(epochs["mean_initial_multiplier_1"].isna().all())
        self.assertFalse(epochs["mean_delta_e"].isna().any())

    def test_properties_comments(self):
        path = self.root / "x.properties"
        path.write_text("# c\ngTokenCount = 300 # per type\n\nimport(base.properties)\n"
                        "gName=a#b\n")
        self.assertEqual(read_properties(path), {"gTokenCount": "300", "gName": "a#b"})


if __name__ == "__main__":
    unittest.main()
