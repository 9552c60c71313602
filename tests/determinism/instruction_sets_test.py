#!/usr/bin/python3
"""The same run gives the same bits with and without AVX-512.

On a processor with AVX-512 the rays walk in 16-lane vectors (core/sense/lane_walk.cpp,
lane_finish.cpp), headings' cos and sin, overlaps and neighbours are computed sixteen at a time,
and mEDEA_rf's network runs its AVX-512 clone; without it, one ray at a time with SSE2, scalar
or SSE loops, and the network's AVX2 clone. Valgrind's processor has no AVX-512 (its CPUID
hides it), so a run under `valgrind --tool=none` takes every one of those other paths (which
`swarmsim --version` tells: "ray kernels SSE2"). Each
case runs natively and under valgrind, and the state hashes in run.json must be equal.
"""

from pathlib import Path
import json
import os
import shutil
import subprocess
import tempfile
import unittest

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("SWARMSIM_BINARY", ROOT / "build" / "swarmsim"))

CASES = {
    "wander, 2x1150 tokens": ["-l", "config/wander.properties", "--set", "gTokenCount=1150"],
    "mEDEA_rf evo_il, balanced": ["-l", "config/gecco2017/balanced-s5000-evo_il.properties"],
    "mEDEA_rf il, scarce, obstacles arena": [
        "-l", "config/gecco2017/scarce-s0-il.properties",
        "--set", "gEnvironmentImageFilename=data/arena_obstacles.png"],
}


def state_hash(arguments, out, under_valgrind):
    command = [str(BINARY), *arguments, "--seed", "3", "--iterations", "400", "--out", str(out),
               "--quiet", "--set", "gSnapshots=false"]
    if under_valgrind:
        command = ["valgrind", "--tool=none", "-q", "--error-exitcode=3", *command]
    env = dict(os.environ, SDL_VIDEODRIVER="dummy")
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=600)
    if done.returncode != 0:
        raise AssertionError(f"{' '.join(command)} exited {done.returncode}: {done.stderr}")
    return json.loads((out / "run.json").read_text())["state_hash"]


def version(under_valgrind):
    command = [str(BINARY), "--version"]
    if under_valgrind:
        command = ["valgrind", "--tool=none", "-q", *command]
    return subprocess.run(command, capture_output=True, text=True, check=True).stdout


class InstructionSetsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # valgrind comes with the profiler tools (tools/setup installs what is missing)
        if shutil.which("valgrind") is None:
            subprocess.run([str(ROOT / "tools" / "setup"), "--with-profiler"], check=True)

    def setUp(self):
        # the two runs must take different paths: AVX-512 natively, SSE2 under valgrind
        native = version(False)
        if "ray kernels AVX-512" not in native:
            self.skipTest(f"this processor runs no AVX-512 kernels ({native.strip()}): both "
                          "runs would take the same paths")
        self.assertIn("ray kernels SSE2", version(True))

    def test_the_same_state_with_and_without_avx512(self):
        for name, arguments in CASES.items():
            with self.subTest(name), tempfile.TemporaryDirectory() as tmp:
                native = state_hash(arguments, Path(tmp) / "native", False)
                emulated = state_hash(arguments, Path(tmp) / "valgrind", True)
                self.assertEqual(native, emulated, name)


if __name__ == "__main__":
    unittest.main()
