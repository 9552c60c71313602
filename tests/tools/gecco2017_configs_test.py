#!/usr/bin/python3
"""Tests of tools/gen_gecco2017_configs.py: the published set as it is, and a calibrated set
made from a roots.json (its values, its --set pairs, where each value came from)."""

import importlib.util
import json
import os
from pathlib import Path
import subprocess
import tempfile
import unittest

ROOT = Path(__file__).resolve().parents[2]
GENERATOR = ROOT / "tools" / "gen_gecco2017_configs.py"
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))


def roots_document(points, settings=()):
    return {"command": "tools/calibrate --roots --counts 300,625,1150", "commit": "0123456789abcdef",
            "date": "2026-12-24", "settings": list(settings),
            "points": [{"token_count": count, "status": status, "value": value,
                        "low": value * 0.99, "high": value * 1.01}
                       for count, value, status in points]}


def generate(*arguments):
    return subprocess.run(["/usr/bin/python3", str(GENERATOR), *arguments], capture_output=True,
                          text=True, timeout=60)


def run_two_iterations(properties: Path, out: Path):
    """the simulator on PROPERTIES for two iterations into OUT (a run loads the images, which
    --print-config does not)"""
    return subprocess.run([str(BINARY), "-l", str(properties), "--seed", "1", "--iterations", "2",
                           "--out", str(out)], capture_output=True, text=True, timeout=60)


def keys(path: Path) -> dict:
    entries = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if "=" in line:
            key, _, value = line.partition("=")
            entries[key.strip()] = value.strip()
    return entries


class CalibratedSetTest(unittest.TestCase):
    def test_the_values_settings_and_provenance_of_a_calibrated_set(self):
        with tempfile.TemporaryDirectory() as tmp:
            roots = Path(tmp) / "roots.json"
            roots.write_text(json.dumps(roots_document(
                [(300, 703.4, "converged"), (625, 551.6, "converged"),
                 (1150, 474.49, "converged")], ["gRobotDiameter=5", "gEnergyAtLoad=start"])))
            out = Path(tmp) / "set"
            done = generate("--calibration", str(roots), "--out", str(out))
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(len(list(out.glob("*-s*-*.properties"))), 36)
            # the paper's counts with the neutral values, rounded to whole values
            scarce = keys(out / "scarce-s5000-il.properties")
            self.assertEqual((scarce["gTokenCount"], scarce["gTokenValue"]), ("300", "703"))
            abundant = keys(out / "abundant-s0-evo.properties")
            self.assertEqual((abundant["gTokenCount"], abundant["gTokenValue"]), ("1150", "474"))
            # the search's --set pairs: an existing key replaced in place, a new one added
            base = keys(out / "base.properties")
            self.assertEqual(base["gRobotDiameter"], "5")
            self.assertEqual(base["gEnergyAtLoad"], "start")
            self.assertEqual(base["gController"], "medea_rf")
            # each file says where its value came from
            text = (out / "balanced-s0-baseline.properties").read_text()
            self.assertIn("tools/calibrate --roots --counts 300,625,1150", text)
            self.assertIn("0123456789ab", text)
            self.assertIn("2026-12-24", text)
            self.assertIn("[546.1, 557.1]", text)
            # its arena found wherever the set lies, and the set one the simulator runs
            self.assertTrue((out / base["gEnvironmentImageFilename"]).is_file(),
                            base["gEnvironmentImageFilename"])
            if BINARY.is_file():
                check = run_two_iterations(out / "scarce-s5000-il.properties", Path(tmp) / "run")
                self.assertEqual(check.returncode, 0, check.stderr)

    def test_every_set_in_the_repository_runs(self):
        # (one experiment of each set the campaigns run, two iterations: its imports and
        # images found from where the set lies)
        sets = [ROOT / "config" / "gecco2017", ROOT / "config" / "gecco2017-calibrated",
                *sorted((ROOT / "config" / "gecco2017-sensitivity").iterdir())]
        if not BINARY.is_file():
            self.skipTest(f"no binary at {BINARY}")
        with tempfile.TemporaryDirectory() as tmp:
            for folder in sets:
                with self.subTest(folder=folder.name):
                    run = run_two_iterations(folder / "abundant-s5000-evo_il.properties",
                                             Path(tmp) / folder.name)
                    self.assertEqual(run.returncode, 0, run.stderr)

    def test_a_set_names_its_arena_from_where_it_lies(self):
        # (in the repository relative to the set's folder at any depth, so that a clone
        # moves with it; outside it absolute)
        spec = importlib.util.spec_from_file_location("gen_gecco2017_configs", GENERATOR)
        generator = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(generator)
        self.assertEqual(generator.arena_path(ROOT / "config" / "gecco2017"),
                         "../../data/arena_square.png")
        self.assertEqual(generator.arena_path(ROOT / "config" / "gecco2017-sensitivity" / "x"),
                         "../../../data/arena_square.png")
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(generator.arena_path(Path(tmp)), str(ROOT / "data" / "arena_square.png"))

    def test_a_root_that_did_not_converge_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            roots = Path(tmp) / "roots.json"
            roots.write_text(json.dumps(roots_document(
                [(300, 703.4, "converged"), (625, 551.6, "budget"), (1150, 474.5, "converged")])))
            out = Path(tmp) / "set"
            done = generate("--calibration", str(roots), "--out", str(out))
            self.assertEqual(done.returncode, 2)
            self.assertEqual(len(done.stderr.strip().splitlines()), 1)
            self.assertIn("625 tokens did not converge", done.stderr)
            self.assertFalse(out.exists())

    def test_the_published_set_is_what_the_generator_writes(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(generate("--out", tmp).returncode, 0)
            published = ROOT / "config" / "gecco2017"
            names = sorted(p.name for p in published.glob("*.properties"))
            self.assertEqual(names, sorted(p.name for p in Path(tmp).glob("*.properties")))
            for name in names:
                if name == "base.properties":
                    # (its comment lines wait for the shipped campaign, which hashes the file;
                    # the arena named from each folder, the same file)
                    ours, theirs = keys(published / name), keys(Path(tmp) / name)
                    arena = "gEnvironmentImageFilename"
                    self.assertEqual((published / ours.pop(arena)).resolve(),
                                     (Path(tmp) / theirs.pop(arena)).resolve())
                    self.assertEqual(ours, theirs)
                else:
                    self.assertEqual((published / name).read_text(),
                                     (Path(tmp) / name).read_text(), name)

if __name__ == "__main__":
    unittest.main()
