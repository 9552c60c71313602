"""Campaign spec parsing and validation: every problem is one clear error, exit 2."""

import textwrap
import unittest
from pathlib import Path

from campaign_testlib import REPO, WANDER_PROPERTIES, CampaignTestCase, campaign, write_spec

from swarmsim_campaign.spec import SpecError, load_spec


class SpecParsingTest(CampaignTestCase):
    needs_simulator = False

    def write(self, text: str, file_name: str = "spec.toml") -> Path:
        spec = self.folder / file_name
        spec.write_text(textwrap.dedent(text), encoding="utf-8")
        return spec

    # a listed experiment resolves into one run per seed with the documented run dirs
    def test_files_list_resolves_to_runs_and_commands(self):
        spec = load_spec(write_spec(self.folder, [WANDER_PROPERTIES], [3, 1], 500,
                                    overrides={"gWanderSpeed": "0.5"}))
        self.assertEqual(spec.iterations, 500)
        self.assertEqual([e.name for e in spec.experiments], ["wander"])
        runs = spec.runs()
        self.assertEqual([r.seed for r in runs], [3, 1])
        self.assertEqual(runs[0].run_dir, self.folder / "campaign" / "wander" / "seed-3")
        command = spec.swarmsim_command(runs[0])
        self.assertEqual(command[1:3], ["-l", str(WANDER_PROPERTIES)])
        self.assertIn("gWanderSpeed=0.5", command)
        self.assertEqual(command[command.index("--seed") + 1], "3")
        self.assertEqual(command[command.index("--iterations") + 1], "500")
        self.assertEqual(command[command.index("--out") + 1], str(runs[0].run_dir))

    # pattern x factors expands in order; seeds default to 1..30; paths are from root
    def test_pattern_product_and_defaults(self):
        data = self.folder / "config"
        data.mkdir()
        for env in ("poor", "rich"):
            for variant in ("a", "b", "c"):
                (data / f"{env}-s0-{variant}.properties").write_text("gMaxIt = 10\n")
        spec = load_spec(self.write("""\
            [campaign]
            iterations = 10
            [experiments]
            pattern = "config/{env}-s{season}-{variant}.properties"
            [experiments.factors]
            env = ["poor", "rich"]
            season = [0]
            variant = ["a", "b", "c"]
            """))
        self.assertEqual([e.name for e in spec.experiments],
                         ["poor-s0-a", "poor-s0-b", "poor-s0-c", "rich-s0-a", "rich-s0-b", "rich-s0-c"])
        self.assertEqual(spec.seeds, tuple(range(1, 31)))
        self.assertEqual(len(spec.runs()), 6 * 30)
        self.assertEqual(spec.name, "spec")
        self.assertEqual(spec.campaign_dir, self.folder / "runs" / "spec")
        self.assertEqual(spec.binary, self.folder / "build" / "swarmsim")

    # seed ranges and boolean overrides take their documented forms
    def test_seed_range_and_boolean_override(self):
        spec = load_spec(self.write(f"""\
            [campaign]
            iterations = 10
            seeds = {{ first = 4, last = 6 }}
            overrides = {{ gSnapshots = false, gTokenCount = 12 }}
            [experiments]
            files = ["{WANDER_PROPERTIES}"]
            """))
        self.assertEqual(spec.seeds, (4, 5, 6))
        self.assertEqual(spec.overrides, (("gSnapshots", "false"), ("gTokenCount", "12")))

    # an experiment's fingerprint covers the files it imports, so editing those is noticed
    def test_fingerprint_follows_imports(self):
        (self.folder / "shared").mkdir()
        base = self.folder / "shared" / "base.properties"
        base.write_text("gMaxIt = 10\n")
        experiment = self.folder / "one.properties"
        experiment.write_text("# an experiment\nimport(shared/base.properties)\ngSeasonLength = 5\n")
        spec_path = self.write(f'[campaign]\niterations = 5\n[experiments]\nfiles = ["{experiment}"]\n')
        before = load_spec(spec_path).experiments[0].properties_sha256
        self.assertEqual(load_spec(spec_path).experiments[0].properties_sha256, before)
        base.write_text("gMaxIt = 20\n")
        self.assertNotEqual(load_spec(spec_path).experiments[0].properties_sha256, before)

    # unknown fields, at any level, are named in the error
    def test_unknown_fields_are_rejected(self):
        spec = self.write(f"""\
            [campaign]
            iterations = 10
            iteration = 20
            seeds = {{ first = 1, lats = 3 }}
            [experiments]
            files = ["{WANDER_PROPERTIES}"]
            [extra]
            """)
        with self.assertRaises(SpecError) as raised:
            load_spec(spec)
        message = str(raised.exception)
        for name in ("`campaign.iteration`", "`campaign.seeds.lats`", "`extra`"):
            self.assertIn(name, message)

    # every missing experiment file is listed in one error
    def test_missing_files_are_listed_together(self):
        spec = self.write(f"""\
            [campaign]
            iterations = 10
            [experiments]
            files = ["{WANDER_PROPERTIES}", "config/nope-1.properties", "config/nope-2.properties"]
            """)
        with self.assertRaises(SpecError) as raised:
            load_spec(spec)
        message = str(raised.exception)
        self.assertIn("2 experiment file(s) missing", message)
        self.assertIn(str(self.folder / "config" / "nope-1.properties"), message)
        self.assertIn(str(self.folder / "config" / "nope-2.properties"), message)
        self.assertNotIn(str(WANDER_PROPERTIES), message)

    # bad values each give a reason
    def test_bad_values(self):
        cases = {
            "iterations = 0": "campaign.iterations",
            'iterations = "many"': "campaign.iterations",
            "iterations = 5\nseeds = []": "campaign.seeds",
            "iterations = 5\nseeds = [1, 1]": "a seed is listed twice",
            "iterations = 5\nseeds = { first = 5, last = 2 }": "campaign.seeds",
            "iterations = 5\noverrides = { a = [1] }": "campaign.overrides.a",
        }
        for campaign_lines, expected in cases.items():
            with self.subTest(campaign_lines=campaign_lines):
                spec = self.write(f"[campaign]\n{campaign_lines}\n[experiments]\n"
                                  f'files = ["{WANDER_PROPERTIES}"]\n')
                with self.assertRaises(SpecError) as raised:
                    load_spec(spec)
                self.assertIn(expected, str(raised.exception))

    # experiments need exactly one way of naming them, and the pattern must match factors
    def test_experiment_forms(self):
        cases = {
            "": "exactly one of `files` or `pattern`",
            f'files = ["{WANDER_PROPERTIES}"]\npattern = "x"': "exactly one of",
            'pattern = "{a}-{b}.properties"\nfactors = { a = ["x"] }': "placeholder(s) b have no factor",
            'pattern = "{a}.properties"\nfactors = { a = [] }': "experiments.factors.a",
            f'files = ["{WANDER_PROPERTIES}", "{WANDER_PROPERTIES}"]': "repeat: wander",
        }
        for experiment_lines, expected in cases.items():
            with self.subTest(experiment_lines=experiment_lines):
                spec = self.write(f"[campaign]\niterations = 5\n[experiments]\n{experiment_lines}\n")
                with self.assertRaises(SpecError) as raised:
                    load_spec(spec)
                self.assertIn(expected, str(raised.exception))

    # the command line turns any spec problem into one message and exit code 2
    def test_cli_exit_code_2(self):
        broken_toml = self.write("[campaign\n", "broken.toml")
        unknown_field = self.write(f"[campaign]\niterations = 5\ncolour = 1\n[experiments]\n"
                                   f'files = ["{WANDER_PROPERTIES}"]\n', "unknown.toml")
        for command, spec, expected in (("status", broken_toml, "not valid TOML"),
                                        ("run", unknown_field, "`campaign.colour`"),
                                        ("run", self.folder / "absent.toml", "no such spec file")):
            with self.subTest(command=command, expected=expected):
                result = campaign(command, spec)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertIn(expected, result.stderr)
                self.assertEqual(result.stderr.count("campaign:"), 1, result.stderr)

    # --jobs 0 is bad usage too
    def test_cli_rejects_zero_jobs(self):
        result = campaign("run", write_spec(self.folder, [WANDER_PROPERTIES], [1], 10), "--jobs", "0")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--jobs must be at least 1", result.stderr)


class RepositorySpecsTest(unittest.TestCase):
    # the GECCO 2017 campaign: 36 experiments x 30 seeds of 1,000,000 iterations
    def test_gecco2017_campaign(self):
        spec = load_spec(REPO / "prj" / "gecco2017" / "campaign.toml")
        self.assertEqual(len(spec.experiments), 36)
        self.assertEqual(spec.seeds, tuple(range(1, 31)))
        self.assertEqual(spec.iterations, 1_000_000)
        self.assertEqual(len(spec.runs()), 1080)
        self.assertIn("balanced-s15000-evo_il", [e.name for e in spec.experiments])
        self.assertEqual(spec.campaign_dir, REPO / "runs" / "gecco2017")

    # the miniature is a subset of the same experiment files
    def test_gecco2017_mini(self):
        mini = load_spec(REPO / "prj" / "gecco2017" / "mini.toml")
        self.assertEqual(len(mini.experiments), 8)
        self.assertEqual(mini.seeds, (1, 2))
        self.assertEqual(mini.iterations, 10000)
        full = {e.properties for e in load_spec(REPO / "prj" / "gecco2017" / "campaign.toml").experiments}
        self.assertTrue({e.properties for e in mini.experiments} <= full)

    # the quick version covers the whole design with few seeds and iterations
    def test_gecco2017_quick(self):
        quick = load_spec(REPO / "prj" / "gecco2017" / "quick.toml")
        self.assertEqual(len(quick.experiments), 36)
        self.assertEqual(quick.seeds, (1, 2, 3))
        self.assertEqual(quick.iterations, 20000)


if __name__ == "__main__":
    unittest.main()
