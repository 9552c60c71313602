"""Model keys as campaign factors: `gKey = [levels]` in [experiments.factors] becomes
--set gKey=level per experiment, names its folder, and the design (levels, control levels)
is recorded in campaign.json; local, dry-run and Slurm runs pass it alike."""

import json
import os
import subprocess
import textwrap
import time
from pathlib import Path

from campaign_testlib import (REPO, SWARMSIM, WANDER_PROPERTIES, CampaignTestCase, campaign,
                              toml_string)

from swarmsim_campaign.slurm import read_task_table
from swarmsim_campaign.spec import SpecError, load_spec

GECCO = "config/gecco2017/{environment}-s{season}-{variant}.properties"


class KeyFactorSpecTest(CampaignTestCase):
    needs_simulator = False

    def spec(self, experiments: str, seeds: str = "[1]") -> Path:
        path = self.folder / "spec.toml"
        path.write_text(textwrap.dedent(f"""\
            [campaign]
            root = {toml_string(REPO)}
            dir = {toml_string(self.folder / "campaign")}
            binary = {toml_string(SWARMSIM)}
            iterations = 100
            seeds = {seeds}
            """) + textwrap.dedent(experiments), encoding="utf-8")
        return path

    def test_a_key_factor_multiplies_the_experiments_and_names_them(self):
        spec = load_spec(self.spec(f"""\
            [experiments]
            pattern = "{GECCO}"
            [experiments.factors]
            environment = ["balanced"]
            season = [0]
            variant = ["baseline", "il"]
            gLearningValue = ["token", "step"]
            [experiments.control]
            gLearningValue = "token"
            """))
        self.assertEqual([e.name for e in spec.experiments], [
            "balanced-s0-baseline.gLearningValue=token", "balanced-s0-baseline.gLearningValue=step",
            "balanced-s0-il.gLearningValue=token", "balanced-s0-il.gLearningValue=step"])
        step = spec.experiments[1]
        self.assertEqual(step.settings, (("gLearningValue", "step"),))
        self.assertEqual(dict(step.levels), {"environment": "balanced", "season": 0,
                                             "variant": "baseline", "gLearningValue": "step"})
        command = spec.swarmsim_command(spec.runs()[1])
        self.assertEqual(command[command.index("--set") + 1], "gLearningValue=step")
        self.assertTrue(str(spec.runs()[1].run_dir).endswith(
            "balanced-s0-baseline.gLearningValue=step/seed-1"))
        # the design: every factor with its kind, levels and control (default: the first)
        self.assertEqual(spec.design["factors"], [
            {"name": "environment", "kind": "file", "levels": ["balanced"], "control": "balanced"},
            {"name": "season", "kind": "file", "levels": [0], "control": 0},
            {"name": "variant", "kind": "file", "levels": ["baseline", "il"],
             "control": "baseline"},
            {"name": "gLearningValue", "kind": "key", "levels": ["token", "step"],
             "control": "token"}])

    def test_key_factors_with_a_list_of_files(self):
        spec = load_spec(self.spec(f"""\
            [experiments]
            files = [{toml_string(WANDER_PROPERTIES)}]
            [experiments.factors]
            gInitialNumberOfRobots = [10, 20]
            [experiments.control]
            gInitialNumberOfRobots = 20
            """))
        self.assertEqual([e.name for e in spec.experiments], [
            "wander.gInitialNumberOfRobots=10", "wander.gInitialNumberOfRobots=20"])
        self.assertEqual(spec.design["factors"][0]["control"], 20)

    def test_bad_factors_and_controls_are_one_line_each(self):
        cases = {
            'colour = ["red"]': "neither a placeholder of experiments.pattern nor a model key",
            'gLearningValue = ["a b"]': "level 'a b' may hold only",
            'gMaxIt = [5, 6]': "set by campaign.iterations",
            'gLearningValue = ["token", "token"]': "a level is listed twice",
        }
        for factor_line, expected in cases.items():
            with self.subTest(factor_line=factor_line):
                path = self.spec(f"""\
                    [experiments]
                    files = [{toml_string(WANDER_PROPERTIES)}]
                    [experiments.factors]
                    {factor_line}
                    """)
                with self.assertRaises(SpecError) as raised:
                    load_spec(path)
                self.assertIn(expected, str(raised.exception))
                self.assertNotIn("\n", str(raised.exception))
        for control, expected in (('variant = "evo"', "'evo' is not one of its levels"),
                                  ('colour = "red"', "not a factor")):
            with self.subTest(control=control):
                path = self.spec(f"""\
                    [experiments]
                    pattern = "{GECCO}"
                    [experiments.factors]
                    environment = ["balanced"]
                    season = [0]
                    variant = ["baseline", "il"]
                    [experiments.control]
                    {control}
                    """)
                with self.assertRaises(SpecError) as raised:
                    load_spec(path)
                self.assertIn(expected, str(raised.exception))

    # issue 21 cause 12: a misspelled level is one line naming it, not a list of files
    def test_an_unknown_variant_is_one_line(self):
        path = self.spec(f"""\
            [experiments]
            pattern = "{GECCO}"
            [experiments.factors]
            environment = ["scarce", "balanced"]
            season = [0, 5000]
            variant = ["baseline", "evo_ill"]
            """)
        result = campaign("run", path)
        self.assertEqual(result.returncode, 2, result.stderr)
        [line] = result.stderr.strip().splitlines()
        self.assertIn("experiments.factors.variant: level 'evo_ill' has no experiment file", line)
        self.assertIn("4 experiment file(s) missing (of 8)", line)
        self.assertFalse((self.folder / "campaign").exists())

    # issue 21 cause 12: a huge seed range is refused at once, before any memory is spent
    def test_a_huge_seed_range_is_refused_at_once(self):
        for seeds in ("{ first = 1, last = 100000000 }", "{ first = 0, last = 99999 }"):
            with self.subTest(seeds=seeds):
                path = self.spec(f"""\
                    [experiments]
                    files = [{toml_string(WANDER_PROPERTIES)}]
                    """ if "99999 " not in seeds else f"""\
                    [experiments]
                    files = [{toml_string(WANDER_PROPERTIES)}]
                    [experiments.factors]
                    gInitialNumberOfRobots = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
                    """, seeds=seeds)
                started = time.monotonic()
                result = campaign("status", path)
                self.assertLess(time.monotonic() - started, 10)
                self.assertEqual(result.returncode, 2, result.stderr)
                [line] = result.stderr.strip().splitlines()
                self.assertIn("more than the", line)


class KeyFactorRunTest(CampaignTestCase):
    def test_local_and_slurm_runs_pass_the_key_and_campaign_json_records_the_design(self):
        path = self.folder / "spec.toml"
        path.write_text(textwrap.dedent(f"""\
            [campaign]
            root = {toml_string(REPO)}
            dir = {toml_string(self.folder / "campaign")}
            binary = {toml_string(SWARMSIM)}
            iterations = 200
            seeds = [1, 2]
            [experiments]
            files = [{toml_string(WANDER_PROPERTIES)}]
            [experiments.factors]
            gInitialNumberOfRobots = [10, 12]
            """), encoding="utf-8")
        result = campaign("run", path, "--jobs", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        campaign_dir = self.folder / "campaign"
        manifest = json.loads((campaign_dir / "campaign.json").read_text())
        self.assertEqual(manifest["design"]["factors"][0]["levels"], [10, 12])
        self.assertEqual(manifest["experiments"][1]["levels"], {"gInitialNumberOfRobots": 12})
        config = (campaign_dir / "wander.gInitialNumberOfRobots=12" / "seed-2" /
                  "config.properties").read_text()
        self.assertRegex(config, r"gInitialNumberOfRobots\s*=\s*12\b")
        # the Slurm array passes the same --set from its task table
        run_dir = campaign_dir / "wander.gInitialNumberOfRobots=12" / "seed-1"
        run_dir.rename(self.folder / "local-seed-1")
        dry = campaign("run", path, "--backend", "slurm", "--dry-run")
        self.assertEqual(dry.returncode, 0, dry.stderr)
        [script] = (campaign_dir / "slurm").glob("*/job.sh")
        rows = read_task_table(script.parent / "tasks.tsv")
        self.assertEqual(rows[0]["settings"], "gInitialNumberOfRobots=12")
        task = subprocess.run(["bash", str(script)], capture_output=True, text=True, timeout=120,
                              env=dict(os.environ, SLURM_ARRAY_TASK_ID="0", SLURM_JOB_ID="t"))
        self.assertEqual(task.returncode, 0, task.stderr)
        (self.folder / "reference").mkdir()
        (self.folder / "local-seed-1").rename(self.folder / "reference" / "seed-1")
        self.assertSameOutputs(self.folder / "reference",
                               campaign_dir / "wander.gInitialNumberOfRobots=12", ["seed-1"])

    def test_a_bad_key_level_is_refused_before_any_run(self):
        path = self.folder / "spec.toml"
        path.write_text(textwrap.dedent(f"""\
            [campaign]
            root = {toml_string(REPO)}
            dir = {toml_string(self.folder / "campaign")}
            binary = {toml_string(SWARMSIM)}
            iterations = 100
            seeds = [1]
            [experiments]
            pattern = "{GECCO}"
            [experiments.factors]
            environment = ["balanced"]
            season = [0]
            variant = ["baseline"]
            gLearningValue = ["token", "stepp"]
            """), encoding="utf-8")
        result = campaign("run", path)
        self.assertEqual(result.returncode, 2, result.stderr)
        [line] = result.stderr.strip().splitlines()
        self.assertIn("experiment balanced-s0-baseline.gLearningValue=stepp: swarmsim:", line)
        self.assertIn("stepp", line)
        self.assertFalse((self.folder / "campaign").exists())


class FileFactorTest(CampaignTestCase):
    needs_simulator = False

    # several files form a factor `file` that picks the file and sets no key
    def test_several_files_are_a_file_factor(self):
        other = self.folder / "other.properties"
        other.write_text(f"import({WANDER_PROPERTIES})\n")
        path = self.folder / "spec.toml"
        path.write_text(textwrap.dedent(f"""\
            [campaign]
            iterations = 10
            seeds = [1]
            [experiments]
            files = [{toml_string(WANDER_PROPERTIES)}, {toml_string(other)}]
            [experiments.factors]
            gWanderSpeed = [0.5]
            """), encoding="utf-8")
        spec = load_spec(path)
        self.assertEqual([e.name for e in spec.experiments],
                         ["wander.gWanderSpeed=0.5", "other.gWanderSpeed=0.5"])
        self.assertEqual([e.settings for e in spec.experiments],
                         [(("gWanderSpeed", "0.5"),)] * 2)
        self.assertEqual([(f["name"], f["kind"]) for f in spec.design["factors"]],
                         [("file", "file"), ("gWanderSpeed", "key")])
        self.assertEqual(spec.experiments[1].properties, other.resolve())
