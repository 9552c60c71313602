#!/usr/bin/python3
"""prj/gecco2017/sensitivity.py: the committed campaign specs are what it writes, and every
spec whose environments exist passes the campaign runner's own checks (--dry-run)."""

import importlib.util
import os
from pathlib import Path
import subprocess
import tempfile
import unittest

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))
spec = importlib.util.spec_from_file_location("sensitivity", ROOT / "prj/gecco2017/sensitivity.py")
sensitivity = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sensitivity)


class SensitivitySpecsTest(unittest.TestCase):
    def test_the_committed_specs_are_the_scripts(self):
        committed = {p.name: p.read_text()
                     for p in sensitivity.CAMPAIGNS.glob("sensitivity-*.toml")}
        self.assertEqual(committed, sensitivity.spec_texts())

    def test_every_spec_with_its_environments_passes_the_runners_checks(self):
        for name in sensitivity.ALTERNATIVES:
            with self.subTest(name):
                if not (ROOT / sensitivity.config_set(name)).is_dir():
                    continue  # (its neutral line is not found yet: the README says so)
                path = sensitivity.CAMPAIGNS / f"sensitivity-{name}.toml"
                with tempfile.TemporaryDirectory() as folder:
                    done = subprocess.run([str(ROOT / "tools" / "campaign"), "run", str(path),
                                           "--dry-run", "--binary", str(BINARY), "--dir",
                                           str(Path(folder) / "campaign")],
                                          capture_output=True, text=True, timeout=300)
                self.assertEqual(done.returncode, 0, done.stderr)
                self.assertEqual(len(done.stdout.splitlines()), 360)


if __name__ == "__main__":
    unittest.main()
