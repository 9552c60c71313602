"""Shared helpers for the campaign runner tests: temporary specs, running the
real tools/campaign and the real build/swarmsim, comparing run outputs."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CAMPAIGN_TOOL = REPO / "tools" / "campaign"
PYTHON = "/usr/bin/python3"
# the simulator under test; SWARMSIM_BINARY points at another build folder's one
SWARMSIM = Path(os.environ.get("SWARMSIM_BINARY", REPO / "build" / "swarmsim"))
WANDER_PROPERTIES = REPO / "config" / "wander.properties"

sys.path.insert(0, str(REPO / "tools"))


def toml_string(value: str | Path) -> str:
    return json.dumps(str(value))


def write_spec(folder: Path, experiments: list[Path], seeds: list[int], iterations: int,
               overrides: dict[str, str] | None = None, name: str = "test",
               campaign_dir: str = "campaign", extra_campaign_lines: str = "") -> Path:
    """A spec in folder whose root is the repo, listing experiment files by absolute path."""
    override_lines = "\n".join(f"{json.dumps(k)} = {json.dumps(v)}"
                               for k, v in (overrides or {}).items())
    spec = folder / f"{name}.toml"
    spec.write_text(textwrap.dedent(f"""\
        [campaign]
        name = {toml_string(name)}
        root = {toml_string(REPO)}
        dir = {toml_string(folder / campaign_dir)}
        binary = {toml_string(SWARMSIM)}
        iterations = {iterations}
        seeds = {json.dumps(seeds)}
        {extra_campaign_lines}
        [campaign.overrides]
        {override_lines}

        [experiments]
        files = {json.dumps([str(e) for e in experiments])}
        """), encoding="utf-8")
    return spec


def campaign(*arguments: str | Path, timeout: float = 120,
             environment: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """Runs tools/campaign to the end with its output captured."""
    return subprocess.run([PYTHON, str(CAMPAIGN_TOOL), *map(str, arguments)],
                          capture_output=True, text=True, timeout=timeout,
                          env=dict(os.environ, **(environment or {})))


def start_campaign(*arguments: str | Path) -> subprocess.Popen:
    """Starts tools/campaign in the background (its own session, output to files)."""
    return subprocess.Popen([PYTHON, str(CAMPAIGN_TOOL), *map(str, arguments)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def run_json(run_dir: Path) -> dict | None:
    try:
        return json.loads((run_dir / "run.json").read_text())
    except (FileNotFoundError, json.JSONDecodeError):
        return None


def completed_run_dirs(campaign_dir: Path) -> list[Path]:
    return sorted(path.parent for path in campaign_dir.glob("*/seed-*/run.json")
                  if (run_json(path.parent) or {}).get("status") == "complete")


# run.json fields that describe the run itself rather than when or where it ran
DETERMINISTIC_RUN_JSON_FIELDS = ("status", "error", "seed", "iterations", "iterations_done",
                                 "robots", "controller", "properties", "state_hash", "results")
# files whose content depends on the clock (run.json is compared field by field)
NONDETERMINISTIC_FILES = {"run.json", "log.txt"}


def deterministic_outputs(run_dir: Path) -> dict[str, object]:
    """Everything a run wrote that must be identical between two runs of the same seed."""
    outputs: dict[str, object] = {}
    for path in sorted(run_dir.rglob("*")):
        relative = str(path.relative_to(run_dir))
        if path.is_file() and relative not in NONDETERMINISTIC_FILES:
            outputs[relative] = path.read_bytes()
    document = run_json(run_dir) or {}
    outputs["run.json fields"] = {field: document.get(field)
                                  for field in DETERMINISTIC_RUN_JSON_FIELDS}
    return outputs


def swarmsim_processes_writing_to(folder: Path) -> list[int]:
    """Pids of live swarmsim processes whose command line names folder."""
    pids = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            command_line = (proc / "cmdline").read_bytes().split(b"\0")
            state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except (FileNotFoundError, ProcessLookupError, PermissionError, IndexError):
            continue
        if state != "Z" and any(str(folder).encode() in part for part in command_line) \
                and command_line[0].endswith(b"swarmsim"):
            pids.append(int(proc.name))
    return pids


def wait_until(condition, timeout: float, interval: float = 0.05) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(interval)
    return condition()


class CampaignTestCase(unittest.TestCase):
    """A test with a fresh temporary folder; requires the real simulator to be built."""

    needs_simulator = True

    def setUp(self) -> None:
        if self.needs_simulator and not os.access(SWARMSIM, os.X_OK):
            self.fail(f"{SWARMSIM} is not built: build swarmsim before these tests")
        self._temporary = tempfile.TemporaryDirectory(prefix="campaign-test-")
        self.folder = Path(self._temporary.name)

    def tearDown(self) -> None:
        self._temporary.cleanup()

    def assertSameOutputs(self, campaign_a: Path, campaign_b: Path, runs: list[str]) -> None:
        """Every listed run (experiment/seed-n) has identical deterministic outputs in both."""
        for run in runs:
            with self.subTest(run=run):
                a, b = deterministic_outputs(campaign_a / run), deterministic_outputs(campaign_b / run)
                self.assertEqual(sorted(a), sorted(b))
                self.assertTrue(any(name.endswith(".csv") for name in a), f"{run}: no CSV output")
                for name in a:
                    self.assertEqual(a[name], b[name], f"{run}/{name} differs")
