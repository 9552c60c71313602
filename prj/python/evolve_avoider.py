#!/usr/bin/python3
"""Evolves an obstacle avoider in Python: a (1+lambda)-ES over one linear policy that the
whole swarm shares, run by swarmsim's batched controller (one NumPy call per step).

The policy maps each robot's 8 rays (closeness to a wall or a robot, 0 far .. 1 touching,
and a bias) to its two speeds through tanh: speeds = tanh(W @ [closeness, 1]) * limits.
Fitness (Floreano and Mondada's, per robot and step, averaged): how far the robot really
moved as a fraction of the top speed, times (1 - the closeness of the nearest obstacle), so
driving fast and far from walls and others scores, spinning on the spot or pushing against
a wall does not. Each generation prints its best fitness; at the end a PNG plot of fitness
over generations (matplotlib, Agg backend) is written.

usage: PYTHONPATH=build/python prj/python/evolve_avoider.py [--generations 20] [--lam 6]
           [--robots 30] [--steps 400] [--seed 1] [--plot fitness.png]
"""

import argparse
from pathlib import Path
import sys

import numpy as np
import swarmsim

ROOT = Path(__file__).resolve().parents[2]
ARENA = ROOT / "config" / "wander.properties"  # the study's 1024 px square arena
RAYS = 8


class LinearPolicy:
    """the batched controller: every robot's speeds from its readings, one matrix product"""

    def __init__(self, weights, max_speed, max_turn):
        self.w = weights.reshape(2, RAYS + 1).astype(np.float32)
        self.limits = np.array([max_speed, max_turn], dtype=np.float32)
        self.inputs = None

    def control(self, sensors, actuators, iteration):
        if self.inputs is None:
            self.inputs = np.ones((actuators.shape[0], RAYS + 1), dtype=np.float32)
        obstacle = (sensors.kind == swarmsim.HIT_WALL) | (sensors.kind == swarmsim.HIT_ROBOT)
        self.inputs[:, :RAYS] = (1.0 - sensors.distance / sensors.range) * obstacle
        actuators[:] = np.tanh(self.inputs @ self.w.T) * self.limits


class AvoidanceFitness:
    """an observer: each step, distance moved / top speed x (1 - nearest closeness)"""

    def __init__(self, max_speed):
        self.max_speed = max_speed
        self.total, self.samples, self.last = 0.0, 0, None

    def on_start(self, sim):
        self.last = np.stack([sim.robots.x, sim.robots.y]).astype(np.float64)

    def on_step(self, sim):
        now = np.stack([sim.robots.x, sim.robots.y]).astype(np.float64)
        moved = np.hypot(*(now - self.last)) / self.max_speed
        self.last = now
        s = sim.sensors
        obstacle = (s.kind == swarmsim.HIT_WALL) | (s.kind == swarmsim.HIT_ROBOT)
        nearest = ((1.0 - s.distance / s.range) * obstacle).max(axis=1)
        self.total += float((np.minimum(moved, 1.0) * (1.0 - nearest)).sum())
        self.samples += len(moved)

    def value(self):
        return self.total / max(self.samples, 1)


def evaluate(weights, args, seed):
    """the swarm's mean fitness over one run of ARGS.steps iterations"""
    sets = {"gMaxIt": args.steps, "gInitialNumberOfRobots": args.robots, "gSnapshots": False,
            "gWanderCsv": False, "gTokenCount": 50}
    probe = swarmsim.Simulation(ARENA, set=sets, seed=seed)
    max_speed = probe.params["gMaxTranslationalSpeed"]
    max_turn = probe.params["gMaxRotationalSpeed"]
    probe.close()
    fitness = AvoidanceFitness(max_speed)
    sim = swarmsim.Simulation(ARENA, set=sets, seed=seed,
                              controller=LinearPolicy(weights, max_speed, max_turn),
                              observers=[fitness])
    sim.run()
    sim.close()
    return fitness.value()


def plot(history, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    gens = np.arange(len(history))
    ax.plot(gens, [h[0] for h in history], marker="o", label="parent (best so far)")
    ax.plot(gens, [h[1] for h in history], marker=".", alpha=0.6, label="best offspring")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (speed x clearance)")
    ax.set_title("(1+lambda)-ES, shared linear policy")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generations", type=int, default=20)
    ap.add_argument("--lam", type=int, default=6, help="offspring per generation")
    ap.add_argument("--robots", type=int, default=30)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--sigma", type=float, default=0.3, help="mutation step")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--plot", type=Path, default=Path("fitness.png"))
    args = ap.parse_args(argv)
    for name in ("generations", "lam", "robots", "steps"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} must be at least 1")
    rng = np.random.default_rng(args.seed)
    # the parent, and its fitness on the generation's world (a new seed each generation, the
    # parent re-evaluated on it, so that luck does not keep a parent)
    parent = rng.normal(0.0, 0.5, 2 * (RAYS + 1))
    history = []
    for gen in range(args.generations):
        world_seed = args.seed * 1000 + gen
        parent_fit = evaluate(parent, args, world_seed)
        children = [parent + rng.normal(0.0, args.sigma, parent.shape) for _ in range(args.lam)]
        fits = [evaluate(c, args, world_seed) for c in children]
        best = int(np.argmax(fits))
        if fits[best] >= parent_fit:
            parent, parent_fit = children[best], fits[best]
        history.append((parent_fit, fits[best]))
        print(f"generation {gen + 1:3d}/{args.generations}: parent {parent_fit:.4f}, "
              f"best offspring {fits[best]:.4f}", flush=True)
    plot(history, args.plot)
    np.save(args.plot.with_suffix(".npy"), parent)
    print(f"plot: {args.plot}; policy: {args.plot.with_suffix('.npy')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
