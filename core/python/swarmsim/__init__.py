"""swarmsim from Python: drive a run, read the world as NumPy arrays, write controllers and
observers in Python.

    sim = swarmsim.Simulation("config/wander.properties", set={"gMaxIt": 500}, seed=3)
    sim.run()
    sim.state_hash()           # the command line's run.json state hash for the same seed

The engine calls a Python controller once per step for the whole swarm (``control(sensors,
actuators, iteration)``, NumPy arrays); ``PerRobotController`` is the slow per-robot path on
top of it. Observers get the C++ plugins' world-level power (``sim.place_token``,
``sim.set_token_value``, ``sim.teleport_robot``, ``sim.stop(reason)``...) from on_start,
on_step and on_epoch; a refused edit raises ``WorldEditError``. See README.md ("Python")
for the whole interface.
"""

from ._swarmsim import (CarryEvent, Consumption, ConfigError, Simulation, WorldEditError,
                        __version__, git_commit)
from .per_robot import PerRobotController

__all__ = ["Simulation", "ConfigError", "WorldEditError", "Consumption", "CarryEvent",
           "PerRobotController", "__version__", "git_commit", "HIT_NOTHING", "HIT_WALL",
           "HIT_ROBOT", "HIT_TOKEN"]

# sensors.kind: what a ray hit first (core/include/swarmsim/sensors.h, HitKind)
HIT_NOTHING, HIT_WALL, HIT_ROBOT, HIT_TOKEN = 0, 1, 2, 3
