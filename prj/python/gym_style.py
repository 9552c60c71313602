#!/usr/bin/python3
"""A Gymnasium/PettingZoo-style reset/step loop over swarmsim's batched API, with neither
installed: the engine asks a controller for the swarm's speeds once per step, so the wrapper's
controller hands over the actions that step() was given.

    env = SwarmEnv("config/wander.properties", robots=20)
    obs, info = env.reset(seed=1)
    for _ in range(100):
        actions = policy(obs)                    # (robots, 2): translation, rotation
        obs, rewards, terminated, truncated, info = env.step(actions)
        if terminated or truncated:
            obs, info = env.reset()

obs is (robots x rays x 2): each ray's closeness (1 - distance/range) and what it hit (the
kind); rewards (robots,) the energy each robot gained this step (token values). A parallel
multi-agent env in PettingZoo's sense is the same loop with per-robot dicts around the arrays.
"""

from pathlib import Path

import numpy as np
import swarmsim

ROOT = Path(__file__).resolve().parents[2]


class _Hand:
    """the batched controller: the actions of the last env.step()"""

    def __init__(self):
        self.actions = None

    def control(self, sensors, actuators, iteration):
        if self.actions is not None:
            actuators[:] = self.actions  # the engine clamps them to its limits


class SwarmEnv:
    def __init__(self, properties, robots=20, max_steps=500, **sets):
        self.properties = properties
        self.sets = dict(sets, gInitialNumberOfRobots=robots, gMaxIt=max_steps,
                         gSnapshots=False)
        self.max_steps = max_steps
        self.sim = None
        self.hand = _Hand()
        self._seed = 0

    def _observe(self):
        s = self.sim.sensors
        return np.stack([1.0 - s.distance / s.range, s.kind.astype(np.float32)], axis=-1)

    def reset(self, seed=None):
        if self.sim is not None:
            self.sim.close()
        self._seed = self._seed + 1 if seed is None else seed
        self.sim = swarmsim.Simulation(self.properties, set=self.sets, seed=self._seed,
                                       controller=self.hand)
        self.hand.actions = None
        self.sim.step()  # the first readings
        self.energy = self.sim.robots.energy.copy()
        return self._observe(), {"iteration": self.sim.iteration}

    def step(self, actions):
        self.hand.actions = np.asarray(actions, dtype=np.float32)
        self.sim.step()
        energy = self.sim.robots.energy.copy()
        rewards, self.energy = energy - self.energy, energy
        truncated = self.sim.iteration >= self.max_steps
        return self._observe(), rewards, False, truncated, {"iteration": self.sim.iteration}

    def close(self):
        if self.sim is not None:
            self.sim.close()


if __name__ == "__main__":
    env = SwarmEnv(ROOT / "config" / "wander.properties", robots=20, max_steps=200)
    obs, info = env.reset(seed=1)
    total = np.zeros(20)
    for _ in range(199):
        # a random policy: forward at full speed, random turns
        actions = np.column_stack([np.full(20, 2.0), np.random.default_rng(0).normal(0, 20, 20)])
        obs, rewards, terminated, truncated, info = env.step(actions)
        total += rewards
        if terminated or truncated:
            break
    print(f"{info['iteration']} steps, observation {obs.shape}, swarm reward {total.sum():.0f}")
    env.close()
