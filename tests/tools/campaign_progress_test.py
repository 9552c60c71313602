"""The progress line: runs done/total, robot-steps/s and ETA; drawn on terminals only."""

import io
import sys
import unittest
from pathlib import Path
from unittest import mock

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))

from swarmsim_campaign import progress
from swarmsim_campaign.progress import ProgressLine, format_duration, format_rate


class ProgressLineTest(unittest.TestCase):
    # durations and rates read at a glance
    def test_formats(self):
        self.assertEqual(format_duration(42.4), "42s")
        self.assertEqual(format_duration(125), "2m05s")
        self.assertEqual(format_duration(3 * 3600 + 7 * 60), "3h07m")
        self.assertEqual(format_rate(950), "950")
        self.assertEqual(format_rate(3_140_000), "3.14M")

    # throughput over the runs finished now, ETA from their pace; failures counted apart
    def test_text(self):
        clock = [100.0]
        with mock.patch.object(progress.time, "monotonic", lambda: clock[0]):
            line = ProgressLine(io.StringIO(), on_terminal=True)
            line.start(done=10, total=20)
            self.assertEqual(line.text(running=2, remaining=10), "runs 10/20 done, 2 running")
            clock[0] = 110.0
            line.run_finished(True, 1_000_000)
            line.run_finished(False, 0)
            self.assertEqual(line.text(running=2, remaining=8),
                             "runs 11/20 done, 2 running, 1 failed | 100k robot-steps/s | ETA 40s")

    # on a terminal the line is redrawn in place and cleared before messages
    def test_terminal_only(self):
        on_terminal, in_a_file = io.StringIO(), io.StringIO()
        for stream, terminal in ((on_terminal, True), (in_a_file, False)):
            line = ProgressLine(stream, on_terminal=terminal)
            line.start(done=0, total=3)
            line.update(running=1, remaining=3)
            line.message("FAILED x")
            line.finish()
        self.assertTrue(on_terminal.getvalue().startswith("\rruns 0/3 done, 1 running"))
        self.assertIn("\rFAILED x\n", on_terminal.getvalue())
        self.assertEqual(in_a_file.getvalue(), "FAILED x\n")


if __name__ == "__main__":
    unittest.main()
