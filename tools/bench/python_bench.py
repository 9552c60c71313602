#!/usr/bin/python3
"""The Python module's speed: robot-steps/s of Python controllers on the study's arena.

A benchmark, not a test (nothing here asserts on a time). Cases, 100 robots on
data/arena_square.png (config/wander.properties: the study's 1024 px arena, 2 x 300 tokens):

  engine        the C++ wander plugin alone (no Python in the step)
  batched       a wander-like NumPy controller, once per step for the whole swarm
  per-robot     the same rule through PerRobotController (a Python call per robot per step)
  overhead      an empty Python controller against IdleController, a C++ swarm controller
                that asks for nothing: both leave every robot standing, so the world does
                the same work, and the difference is the Python layer's cost per step. Timed
                on the 4-robot test world (tests/scenarios/common/tiny.properties, where the
                engine's own step is small), in alternating rounds, the median of the paired
                differences (this machine's speed drifts)

usage: PYTHONPATH=build/python tools/bench/python_bench.py [--steps N] [--rounds R] [--cpu C]
(pinned to processor C, default 0: one core)
"""

import argparse
import os
from pathlib import Path
import time

import numpy as np
import swarmsim

ROOT = Path(__file__).resolve().parents[2]
WANDER = ROOT / "config" / "wander.properties"
TINY = ROOT / "tests" / "scenarios" / "common" / "tiny.properties"
QUIET = {"gSnapshots": False, "gWanderCsv": False}


class NumpyWander:
    """wander's rule over arrays: turn away from walls and robots by their closeness
    ((1 - d/range)^2, weighted by how far ahead the ray looks), slow down for what is ahead
    (the two forward rays), and add a small random turn. Every reading is within [0, range],
    so 1 - d/range needs no clip; a handful of NumPy calls on (robots x rays) arrays"""

    def __init__(self, layout, robots, seed=1):
        angles = np.radians([a for _, _, a in layout])
        self.lateral = np.array([l for _, l, _ in layout], dtype=np.float32)
        self.sin = np.sin(angles).astype(np.float32)
        # push to the left (+) for a hit on the right of the heading, weighted by frontness
        self.frontness = (0.5 * (1.0 + np.cos(angles))).astype(np.float32)
        self.ahead = [i for i, a in enumerate(angles) if np.cos(a) > 0.7]
        self.rng = np.random.default_rng(seed)

    def control(self, sensors, actuators, iteration):
        d = sensors.distance
        obstacle = (sensors.kind - np.uint8(1)) < 2  # HIT_WALL or HIT_ROBOT
        nearness = 1.0 - d * np.float32(1.0 / sensors.range)
        closeness = nearness * nearness * obstacle
        side = np.sign(self.lateral + d * self.sin)
        turn = (closeness * side) @ -self.frontness
        ahead = closeness[:, self.ahead].max(axis=1)
        actuators[:, 0] = 2.0 - 2.0 * ahead
        actuators[:, 1] = 30.0 * turn + self.rng.normal(0.0, 2.0, len(turn))


class PerRobotWander(swarmsim.PerRobotController):
    """the same rule one robot at a time (NumPy on 8 rays, a Python call per robot)"""

    def __init__(self, batched):
        self.b = batched

    def robot_control(self, robot, sensors, iteration):
        b = self.b
        d = sensors.distance
        obstacle = (sensors.kind - np.uint8(1)) < 2
        nearness = 1.0 - d * np.float32(1.0 / sensors.range)
        closeness = nearness * nearness * obstacle
        turn = (closeness * np.sign(b.lateral + d * b.sin)) @ -b.frontness
        return 2.0 - 2.0 * closeness[b.ahead].max(), 30.0 * turn + b.rng.normal(0.0, 2.0)


class Empty:
    def control(self, sensors, actuators, iteration):
        pass


def layout_of(sim):
    text = sim.params["gSensorLayout"]
    return [tuple(float(v) for v in ray.split(",")) for ray in text.split(";")]


def timed(make_controller, steps, extra=None, properties=WANDER):
    """seconds per step of STEPS steps after 200 warm-up steps"""
    sets = dict(QUIET, gMaxIt=steps + 200, **(extra or {}))
    sim = swarmsim.Simulation(properties, set=sets, seed=1)
    controller = make_controller(sim) if make_controller else None
    if controller is not None:
        sim.close()
        sim = swarmsim.Simulation(properties, set=sets, seed=1, controller=controller)
    sim.step(200)
    t0 = time.perf_counter()
    sim.step(steps)
    seconds = time.perf_counter() - t0
    robots = sim.params["gInitialNumberOfRobots"]
    sim.close()
    return seconds / steps, robots


def best(rounds, *args, **kw):
    results = [timed(*args, **kw) for _ in range(rounds)]
    return min(r[0] for r in results), results[0][1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--cpu", type=int, default=0)
    a = ap.parse_args()
    os.sched_setaffinity(0, {a.cpu})
    batched = lambda sim: NumpyWander(layout_of(sim), sim.params["gInitialNumberOfRobots"])
    per_robot = lambda sim: PerRobotWander(batched(sim))
    cases = [
        ("engine (C++ wander)", None, a.steps, None),
        ("batched NumPy wander", batched, a.steps, None),
        ("per-robot wander (slow path)", per_robot, max(a.steps // 20, 50), None),
    ]
    times = {}
    print(f"swarmsim {swarmsim.__version__} ({swarmsim.git_commit}), best of {a.rounds}")
    for name, make, steps, extra in cases:
        per_step, robots = best(a.rounds, make, steps, extra)
        times[name] = per_step
        print(f"{name:34s} {per_step * 1e6:9.1f} us/step  {robots / per_step:12,.0f} robot-steps/s")
    # the Python layer's cost per step: empty against idle, alternating, paired
    idle = lambda sim: swarmsim._swarmsim.IdleController()
    empty = lambda sim: Empty()
    pairs = []
    for _ in range(max(a.rounds, 5)):
        t_idle = timed(idle, 50 * a.steps, properties=TINY)[0]
        t_empty = timed(empty, 50 * a.steps, properties=TINY)[0]
        pairs.append((t_idle, t_empty))
    diffs = sorted(e - i for i, e in pairs)
    median = diffs[len(diffs) // 2]
    print(f"{'tiny world, idle C++ controller':34s} {min(p[0] for p in pairs) * 1e6:9.2f} us/step")
    print(f"{'tiny world, empty Python controller':34s} {min(p[1] for p in pairs) * 1e6:9.2f} us/step")
    print(f"{'Python layer overhead':34s} {median * 1e6:9.2f} us/step (median of {len(diffs)} "
          f"paired rounds; range {diffs[0] * 1e6:.2f} .. {diffs[-1] * 1e6:.2f})")


if __name__ == "__main__":
    main()
