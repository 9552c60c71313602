"""One run of the command line and its state hash, for the determinism tests."""

from pathlib import Path
import json
import os
import subprocess

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))


def state_hash(properties, iterations, overrides, out, seed, threads=None):
    """Runs PROPERTIES for ITERATIONS with SEED (and gThreads = THREADS when given) and the
    --set OVERRIDES into OUT, without snapshots; the state hash of its run.json."""
    command = [str(BINARY), "-l", properties, "--seed", str(seed), "--iterations",
               str(iterations), "--out", str(out), "--quiet", "--set", "gSnapshots=false"]
    if threads is not None:
        command += ["--set", f"gThreads={threads}"]
    for override in overrides:
        command += ["--set", override]
    env = dict(os.environ, SDL_VIDEODRIVER="dummy")
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        raise AssertionError(f"{' '.join(command)} exited {done.returncode}: {done.stderr}")
    return json.loads((out / "run.json").read_text())["state_hash"]
