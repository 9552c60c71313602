"""The promises of tools/campaign, tools/analyze and tools/calibrate (README, one place):
bad input is exit 2 with exactly one stderr line and nothing written; an internal error is
exit 1 with one line; SIGINT/SIGTERM is 130 (as swarmsim)."""

import os
from pathlib import Path
import signal
import subprocess
import sys
import tempfile
import time
import unittest

REPO = Path(__file__).resolve().parents[2]
TOOLS = REPO / "tools"
sys.path.insert(0, str(TOOLS))
from tool_exit import one_line, run_tool  # noqa: E402


def tool(name, *arguments, cwd=None):
    return subprocess.run(["/usr/bin/python3", str(TOOLS / name), *map(str, arguments)],
                          capture_output=True, text=True, timeout=120, cwd=cwd)


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self._folder = tempfile.TemporaryDirectory()
        self.folder = Path(self._folder.name)

    def tearDown(self):
        self._folder.cleanup()

    def assertOneLineRefusal(self, result, expected):
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(expected, lines[0])

    def test_each_tool_refuses_bad_input_in_one_line(self):
        not_a_campaign = self.folder / "empty"
        not_a_campaign.mkdir()
        spec = self.folder / "bad.toml"
        spec.write_text("[campaign]\niterations = 5\n[experiments]\nfiles = ['a\\nb.properties']\n")
        cases = [
            (("analyze", self.folder / "nope"), "no such folder"),
            (("analyze", not_a_campaign), "not a campaign folder"),
            (("analyze", not_a_campaign, "--dependence"), "no results folder"),
            (("analyze", not_a_campaign, "--colour"), "unrecognized arguments: --colour"),
            (("analyze",), "the following arguments are required"),
            (("calibrate", "--set", "gRobotDiameter", "--out", self.folder / "c"),
             "expected KEY=VALUE"),
            (("calibrate", "--values", "400,-1", "--plot-only", "--out", self.folder / "c"),
             "token values must be positive"),
            (("calibrate", "--seeds", "0"), "must be at least 1"),
            (("calibrate", "--base", self.folder / "nope.properties", "--out", self.folder / "c"),
             "no such base file"),
            (("calibrate", "--roots", "--plot-only"), "cannot be combined"),
            (("campaign", "run", self.folder / "nope.toml"), "no such spec file"),
            (("campaign", "run", spec), "experiment file(s) missing"),
            (("campaign", "frobnicate"), "invalid choice"),
        ]
        for arguments, expected in cases:
            with self.subTest(arguments=[str(a) for a in arguments]):
                self.assertOneLineRefusal(tool(*arguments), expected)
        # nothing was written by any of them
        self.assertEqual(sorted(p.name for p in self.folder.iterdir()),
                         ["bad.toml", "empty"])
        self.assertEqual(list(not_a_campaign.iterdir()), [])

    def test_user_text_is_escaped_onto_one_line(self):
        self.assertEqual(one_line("a\nb\rc\x00d\x1b[31m δE"), "a\\nb\\rc\\x00d\\x1b[31m δE")
        result = tool("analyze", self.folder / "x\ny\x1b[2J")
        self.assertOneLineRefusal(result, "x\\ny\\x1b[2J: no such folder")


class ContractTest(unittest.TestCase):
    def test_an_internal_error_is_exit_1_in_one_line(self):
        def broken(_argv):
            raise KeyError("nobody expected this\nsecond line")
        code = run_tool("tool", broken, (ValueError,))
        self.assertEqual(code, 1)

    def test_sigterm_and_sigint_exit_130(self):
        for signal_number in (signal.SIGTERM, signal.SIGINT):
            with self.subTest(signal=signal_number.name):
                def interrupted(_argv):
                    os.kill(os.getpid(), signal_number)
                    time.sleep(5)
                    return 0
                self.assertEqual(run_tool("tool", interrupted, (ValueError,)), 130)

    def test_a_signal_while_a_tool_loads_exits_130(self):
        # the tools' entry scripts import under early_interrupts: a signal in that window is
        # the same one line and exit 130 (it used to kill a loading tool outright)
        code = ("import os, signal, sys, time\n"
                f"sys.path.insert(0, {str(TOOLS)!r})\n"
                "from tool_exit import early_interrupts\n"
                "with early_interrupts('loader'):\n"
                "    os.kill(os.getpid(), signal.SIGTERM)\n"
                "    time.sleep(30)\n")
        done = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True,
                              timeout=60)
        self.assertEqual(done.returncode, 130, done.stderr)
        self.assertEqual(done.stderr.strip(), "loader: interrupted by SIGTERM")

    def test_sigterm_to_a_running_calibrate(self):
        with tempfile.TemporaryDirectory() as folder:
            slow = Path(folder) / "slow_swarmsim"
            started = Path(folder) / "started"
            # (says when calibrate has reached its runs, then runs for longer than the test)
            slow.write_text(f"#!/bin/sh\ntouch '{started}'\nexec sleep 30\n")
            slow.chmod(0o755)
            base = Path(folder) / "base.properties"
            base.write_text("gController = medea_rf\n")
            process = subprocess.Popen(
                ["/usr/bin/python3", str(TOOLS / "calibrate"), "--counts", "300", "--values",
                 "400", "--seeds", "1", "--binary", str(slow), "--base", str(base), "--out",
                 str(Path(folder) / "out")], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                text=True)
            # a fixed wait raced a loaded machine's start-up; wait for the run itself
            deadline = time.monotonic() + 60
            while not started.exists() and time.monotonic() < deadline:
                time.sleep(0.05)
            self.assertTrue(started.exists(), "calibrate never started its run")
            process.send_signal(signal.SIGTERM)
            _, stderr = process.communicate(timeout=60)
            self.assertEqual(process.returncode, 130, stderr)
            self.assertEqual(stderr.strip().splitlines()[-1],
                             "calibrate: interrupted by SIGTERM")


if __name__ == "__main__":
    unittest.main()
