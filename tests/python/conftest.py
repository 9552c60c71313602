"""Shared helpers of the Python module's tests: the repository, the CLI binary, small runs."""

from pathlib import Path
import json
import os
import subprocess

import pytest

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))
# 4 robots, 10 tokens per type, 20 iterations on the 256x256 arena, seed 5
TINY = ROOT / "tests" / "scenarios" / "common" / "tiny.properties"
WANDER = ROOT / "config" / "wander.properties"
MEDEA = ROOT / "config" / "gecco2017" / "balanced-s5000-evo_il.properties"


def cli(*args, cwd=None):
    """the command line's exit code, stdout and stderr"""
    done = subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, env=dict(os.environ, SDL_VIDEODRIVER="dummy"))
    return done.returncode, done.stdout, done.stderr


def cli_run(tmp_path, properties, *sets, name="cli"):
    """runs the command line quietly into TMP_PATH/NAME; returns its run.json"""
    out = tmp_path / name
    args = ["-l", properties, "--out", out, "--quiet"]
    for s in sets:
        args += ["--set", s]
    code, _, err = cli(*args)
    assert code == 0, err
    return json.loads((out / "run.json").read_text())


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """the test runs in an empty folder of its own"""
    monkeypatch.chdir(tmp_path)
    return tmp_path
