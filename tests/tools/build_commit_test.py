#!/usr/bin/python3
"""The binary names the commit it was built from (not the one CMake was configured at)."""

from pathlib import Path
import os
import re
import subprocess
import unittest

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))


def git(*args):
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)


class BuildCommitTest(unittest.TestCase):
    def test_version_names_this_checkouts_commit(self):
        head = git("rev-parse", "--short=12", "HEAD")
        if head.returncode != 0:
            self.skipTest("not a git checkout")
        done = subprocess.run([str(BINARY), "--version"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        m = re.match(r"^swarmsim \S+ \(([0-9a-f]{12})(-dirty)?\), ray kernels (AVX-512|SSE2|scalar)$",
                     done.stdout.strip())
        self.assertIsNotNone(m, done.stdout)
        # (the build runs before the tests, so the commit is the checkout's HEAD, and dirty
        # exactly when tracked files differ from it)
        self.assertEqual(m.group(1), head.stdout.strip(),
                         f"{BINARY} was built from {m.group(1)}, the checkout is at "
                         f"{head.stdout.strip()}: build again (tools/build) before testing")
        dirty = git("diff", "--quiet", "HEAD", "--").returncode != 0
        self.assertEqual(m.group(2) is not None, dirty)


if __name__ == "__main__":
    unittest.main()
