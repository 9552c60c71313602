#!/usr/bin/python3
"""Tests of tools/check-commits on a scratch repository: short subjects pass, a long subject
or a body without its blank line fails, each named in one line."""

from pathlib import Path
import shutil
import subprocess
import tempfile
import unittest

SCRIPT = Path(__file__).resolve().parents[2] / "tools" / "check-commits"


def git(repo: Path, *arguments):
    return subprocess.run(["git", "-C", str(repo), *arguments], capture_output=True, text=True,
                          check=True).stdout.strip()


def commit(repo: Path, message: str):
    (repo / "file").write_text(message)
    git(repo, "add", "file")
    git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", message)
    return git(repo, "rev-parse", "HEAD")


class CheckCommitsTest(unittest.TestCase):
    def check(self, repo: Path, base: str):
        return subprocess.run([str(repo / "tools" / "check-commits"), base], capture_output=True,
                              text=True, timeout=60)

    def test_subjects_and_bodies(self):
        with tempfile.TemporaryDirectory() as tmp:
            repo = Path(tmp)
            git(repo, "init", "-q")
            (repo / "tools").mkdir()
            shutil.copy(SCRIPT, repo / "tools" / "check-commits")
            base = commit(repo, "x" * 300)  # before the rule: never checked
            commit(repo, "Add a thing\n\nWhy, with numbers: 3.1 M robot-steps/s.")
            self.assertEqual(self.check(repo, base).returncode, 0)
            long = commit(repo, "Make " + "a very long subject " * 5)
            done = self.check(repo, base)
            self.assertEqual(done.returncode, 1)
            self.assertIn(long[:12], done.stderr)
            self.assertIn("at most 72", done.stderr)
            self.assertEqual(len(done.stderr.strip().splitlines()), 1)
            glued = commit(repo, "Fix it\nno blank line before this body")
            done = self.check(repo, long)
            self.assertEqual(done.returncode, 1)
            self.assertIn(glued[:12], done.stderr)
            self.assertIn("blank line", done.stderr)
            self.assertEqual(self.check(repo, "0" * 40).returncode, 2)


if __name__ == "__main__":
    unittest.main()
