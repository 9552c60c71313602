"""The per-robot convenience controller: the slow path.

pyroborobo's design calls Python once per robot per step; swarmsim calls it once per step for
the whole swarm. PerRobotController gives the first shape on top of the second, for code that
thinks one robot at a time: each step it calls ``robot_control(robot, sensors, iteration)``
for every robot in order and fills the batch from the returned (translation, rotation). It
costs a Python call per robot per step (docs/PERFORMANCE.md measures how much); write a
batched ``control(sensors, actuators, iteration)`` over the arrays when speed matters.
"""


class RobotSensors:
    """One robot's readings this step: rows of the swarm's arrays (read-only views)."""

    __slots__ = ("distance", "kind", "type", "index", "range")

    def __init__(self, sensors, robot):
        self.distance = sensors.distance[robot]
        self.kind = sensors.kind[robot]
        self.type = sensors.type[robot]
        self.index = sensors.index[robot]
        self.range = sensors.range


class PerRobotController:
    """Subclass and define robot_control(robot, sensors, iteration) -> (translation, rotation)."""

    def robot_control(self, robot, sensors, iteration):
        raise NotImplementedError("PerRobotController.robot_control(robot, sensors, iteration)")

    def control(self, sensors, actuators, iteration):
        for robot in range(actuators.shape[0]):
            translation, rotation = self.robot_control(robot, RobotSensors(sensors, robot),
                                                       iteration)
            actuators[robot, 0] = translation
            actuators[robot, 1] = rotation
