#!/usr/bin/python3
"""10,000 robots: the same state at 1 and 2 threads, and the state pinned.

A hundred robots, the study's swarm, take the pairwise paths of the neighbour query and of
the overlaps (pinned_hashes_test.py); a large swarm takes the cells instead, and mEDEA_rf's
exchange of genomes is shaped for it (issue 25). These runs are short (start-up is most of
their time): wander and mEDEA_rf EVO+IL at the study's density in a 10240 x 10240 px square
(data/arena_square_10240.png): wander with tokens back after 5 steps (so respawns reach the
near lists), mEDEA_rf with lives of 20 steps (so lives end, inboxes are drawn from and genomes
loaded within the run). Each runs with gThreads = 1 and 2, the state
hashes compared with each other and with the pinned one (`--print` prints the table anew:
`/usr/bin/python3 tests/determinism/large_swarm_test.py --print`).
"""

from pathlib import Path
import json
import sys
import tempfile
import unittest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_state  # noqa: E402

ROOT = run_state.ROOT
# 100 robots and 2x625 tokens per 1024 x 1024 px, ten times the side
LARGE = ["gInitialNumberOfRobots=10000", "gScreenWidth=10240", "gScreenHeight=10240",
         f"gEnvironmentImageFilename={ROOT / 'data' / 'arena_square_10240.png'}",
         "gTokenCount=62500"]

# name: (properties file, iterations, --set overrides), all with seed 5
CASES = {
    "wander, 10,000 robots, respawns after 5": (
        "config/wander.properties", 40, LARGE + ["gTokenRespawnDelay=5"]),
    "medea_rf evo_il, 10,000 robots, lives of 20": (
        "config/gecco2017/balanced-s0-evo_il.properties", 60, LARGE + ["gMaxLifetime=20"]),
}

PINNED = {
    "wander, 10,000 robots, respawns after 5": "54da1180b9900658",
    "medea_rf evo_il, 10,000 robots, lives of 20": "4e6311b761bdad17",
}


def state_hash(properties, iterations, overrides, threads, out):
    return run_state.state_hash(properties, iterations, overrides, out, seed=5,
                                threads=threads)


class LargeSwarmTest(unittest.TestCase):
    def test_one_and_two_threads_give_the_pinned_state(self):
        self.assertEqual(set(CASES), set(PINNED))
        for name, (properties, iterations, overrides) in CASES.items():
            with self.subTest(name), tempfile.TemporaryDirectory() as tmp:
                one = state_hash(properties, iterations, overrides, 1, Path(tmp) / "one")
                two = state_hash(properties, iterations, overrides, 2, Path(tmp) / "two")
                self.assertEqual(one, two, f"{name}: 2 threads differ from 1")
                # (the run on 2 threads stepped on both for the first trial's 24 steps at
                # least, and on one for the next trial's: thread_use.h; so the two-thread
                # paths ran, and a switch between the ways)
                record = json.loads((Path(tmp) / "two" / "run.json").read_text())
                self.assertEqual(record["threads"], 2)
                self.assertGreaterEqual(record["steps_on_all_threads"], 24, name)
                self.assertLessEqual(record["steps_on_all_threads"], iterations - 16, name)
                self.assertEqual(one, PINNED[name], f"{name}: results changed")


def print_table():
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, (properties, iterations, overrides)) in enumerate(CASES.items()):
            got = state_hash(properties, iterations, overrides, 1, Path(tmp) / f"run{k}")
            print(f'    "{name}": "{got}",')


if __name__ == "__main__":
    if sys.argv[1:] == ["--print"]:
        print_table()
    else:
        unittest.main()
