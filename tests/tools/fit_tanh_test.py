#!/usr/bin/python3
"""tools/fit_tanh.py derives the very coefficients plugins/medea_rf/activation.h uses."""

from pathlib import Path
import re
import subprocess
import unittest

ROOT = Path(__file__).resolve().parents[2]


class FitTanhTest(unittest.TestCase):
    def test_the_fit_gives_activation_h_its_coefficients(self):
        done = subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "fit_tanh.py")],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        fitted = {m.group(1): float.fromhex(m.group(2))
                  for m in re.finditer(r"^\s+([pq]\d) = (\S+)f", done.stdout, re.M)}
        self.assertEqual(len(fitted), 10, done.stdout)
        header = (ROOT / "plugins" / "medea_rf" / "activation.h").read_text()
        used = {m.group(1): float.fromhex(m.group(2))
                for m in re.finditer(r"\b([pq]\d) = (-?0x[0-9a-fA-F.]+p-?\d+)f", header)}
        self.assertEqual(sorted(used), ["p1", "p2", "p3", "p4", "p5", "q1", "q2", "q3"])
        for name, value in used.items():
            self.assertEqual(value, fitted[name], name)
        self.assertEqual(fitted["p0"], 1.0)
        self.assertEqual(fitted["q0"], 1.0)
        # the check over every float of [0.5, 9.5]: below 7 ulps and 4.1e-7, never beyond 1
        m = re.search(r"every float of \[0.5, 9.5\]: ([\d.]+) ulps, ([\d.e-]+) absolute, "
                      r"largest ([\d.]+)", done.stdout)
        self.assertIsNotNone(m, done.stdout)
        self.assertLess(float(m.group(1)), 7.0)
        self.assertLess(float(m.group(2)), 4.1e-7)
        self.assertLessEqual(float(m.group(3)), 1.0)


if __name__ == "__main__":
    unittest.main()
