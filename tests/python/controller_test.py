"""Python controllers: the batched control(sensors, actuators, iteration), clamping, the
per-robot slow path, determinism."""

import json

import numpy as np
import pytest
import swarmsim

from conftest import TINY, WANDER

MAX_SPEED, MAX_TURN = 2.0, 30.0  # the engine's defaults (gMaxTranslationalSpeed, ...Rotational)


class Constant:
    """every robot asks for (translation, rotation); records what it was handed"""

    def __init__(self, translation, rotation):
        self.speeds = (translation, rotation)
        self.calls = []

    def control(self, sensors, actuators, iteration):
        self.calls.append((iteration, actuators.shape, actuators.dtype, sensors.distance.shape))
        assert not actuators.any()  # zeroed each step
        actuators[:, 0] = self.speeds[0]
        actuators[:, 1] = self.speeds[1]


def test_called_once_per_step_with_the_whole_swarm(in_tmp):
    c = Constant(1.0, 0.0)
    sim = swarmsim.Simulation(TINY, controller=c)
    sim.step(3)
    assert c.calls == [(i, (4, 2), np.float32, (4, 8)) for i in range(3)]
    np.testing.assert_array_equal(sim.robots.translation, [1.0] * 4)


def test_the_engine_clamps_and_stops_nan(in_tmp):
    sim = swarmsim.Simulation(TINY, controller=Constant(50.0, -400.0))
    sim.step()
    np.testing.assert_array_equal(sim.robots.translation, [MAX_SPEED] * 4)
    np.testing.assert_array_equal(sim.robots.rotation, [-MAX_TURN] * 4)
    sim = swarmsim.Simulation(TINY, controller=Constant(float("nan"), float("nan")))
    x0, h0 = sim.robots.x.copy(), sim.robots.heading.copy()
    sim.step()
    np.testing.assert_array_equal(sim.robots.translation, [0.0] * 4)
    np.testing.assert_array_equal(sim.robots.x, x0)
    np.testing.assert_array_equal(sim.robots.heading, h0)


def test_a_turn_moves_the_heading_by_hand_worked_degrees(in_tmp):
    # a robot standing still and turning 10 degrees a step: 3 steps, 30 degrees (mod 360)
    sim = swarmsim.Simulation(TINY, controller=Constant(0.0, 10.0))
    h0 = sim.robots.heading.astype(np.float64)
    sim.step(3)
    turned = (sim.robots.heading - h0) % 360.0
    np.testing.assert_allclose(turned, [30.0] * 4, atol=1e-3)


def test_a_returned_array_is_taken_and_a_wrong_one_refused(in_tmp):
    class Returns:
        def control(self, sensors, actuators, iteration):
            return [[0.5, 1.0]] * 4

    sim = swarmsim.Simulation(TINY, controller=Returns())
    sim.step()
    np.testing.assert_array_equal(sim.robots.translation, [0.5] * 4)
    np.testing.assert_array_equal(sim.robots.rotation, [1.0] * 4)

    class Wrong:
        def control(self, sensors, actuators, iteration):
            return np.zeros((3, 2))

    sim = swarmsim.Simulation(TINY, controller=Wrong())
    with pytest.raises(ValueError, match=r"shape \(4, 2\)"):
        sim.step()


class Avoider:
    """wander-like, batched: slow down and turn away from what the front rays see"""

    def control(self, sensors, actuators, iteration):
        near = 1.0 - sensors.distance / sensors.range
        wall_or_robot = (sensors.kind == swarmsim.HIT_WALL) | (sensors.kind == swarmsim.HIT_ROBOT)
        threat = np.where(wall_or_robot, near, 0.0)
        actuators[:, 0] = 2.0 * (1.0 - threat[:, 0:2].max(axis=1))
        actuators[:, 1] = 30.0 * (threat[:, 5] - threat[:, 6] + threat[:, 4] - threat[:, 7])


class PerRobotAvoider(swarmsim.PerRobotController):
    """the same rule, one robot at a time (the slow path)"""

    def robot_control(self, robot, sensors, iteration):
        wall_or_robot = (sensors.kind == swarmsim.HIT_WALL) | (sensors.kind == swarmsim.HIT_ROBOT)
        threat = np.where(wall_or_robot, 1.0 - sensors.distance / sensors.range, 0.0)
        return (2.0 * (1.0 - threat[0:2].max()),
                30.0 * (threat[5] - threat[6] + threat[4] - threat[7]))


def run_hash(controller, **kw):
    sim = swarmsim.Simulation(WANDER, set={"gMaxIt": 200, "gSnapshots": False}, seed=4,
                              controller=controller, **kw)
    sim.run()
    return sim.state_hash()


def test_same_seed_same_python_controller_same_hash(in_tmp):
    first = run_hash(Avoider())
    assert run_hash(Avoider()) == first
    # at any thread count
    threads = swarmsim.Simulation(WANDER, set={"gMaxIt": 200, "gSnapshots": False, "gThreads": 2},
                                  seed=4, controller=Avoider())
    threads.run()
    assert threads.state_hash() == first
    # the per-robot path computes the same speeds, so reaches the same state
    assert run_hash(PerRobotAvoider()) == first
    # and the controller matters: the plugin's own controllers end elsewhere
    assert run_hash(None) != first


def test_an_exception_in_control_stops_the_run_and_run_json_records_it(in_tmp):
    class Breaks:
        def control(self, sensors, actuators, iteration):
            if iteration == 3:
                raise ZeroDivisionError("broken at 3")

    sim = swarmsim.Simulation(TINY, controller=Breaks(), out="run")
    with pytest.raises(ZeroDivisionError, match="broken at 3"):
        sim.run()
    assert sim.iteration == 3 and sim.finished
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed"
    assert record["error"] == "ZeroDivisionError: broken at 3"
    with pytest.raises(RuntimeError, match="failed: ZeroDivisionError"):
        sim.step()
    sim.close()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed"
