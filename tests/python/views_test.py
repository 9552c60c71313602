"""The NumPy views: shape, dtype, read-only, zero-copy, valid after close, values."""

import gc
import math
import time

import numpy as np
import pytest
import swarmsim

from conftest import ROOT, TINY, WANDER


def test_shapes_and_dtypes(in_tmp):
    sim = swarmsim.Simulation(TINY)
    r, t, s = sim.robots, sim.tokens, sim.sensors
    for name, dtype in (("x", np.float32), ("y", np.float32), ("heading", np.float32),
                        ("energy", np.float64), ("status", np.uint8),
                        ("translation", np.float32), ("rotation", np.float32)):
        a = getattr(r, name)
        assert a.shape == (4,) and a.dtype == dtype, name
    # 2 types x 10 tokens
    for name, dtype in (("x", np.float32), ("y", np.float32), ("type", np.int32),
                        ("alive", np.uint8)):
        a = getattr(t, name)
        assert a.shape == (20,) and a.dtype == dtype, name
    assert sorted(np.bincount(t.type)) == [10, 10]
    for name, dtype in (("distance", np.float32), ("kind", np.uint8), ("type", np.int32),
                        ("index", np.int32)):
        a = getattr(s, name)
        assert a.shape == (4, 8) and a.dtype == dtype, name
    assert s.range == 196.0
    assert sim.token_values().shape == (20,)


def test_views_are_read_only_and_cannot_be_made_writeable(in_tmp):
    sim = swarmsim.Simulation(TINY)
    arrays = [sim.robots.x, sim.robots.energy, sim.robots.status, sim.tokens.alive,
              sim.sensors.distance, sim.sensors.kind]
    for a in arrays:
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[0] = 1
        with pytest.raises(ValueError):
            a.setflags(write=True)
        # a view of a view is read-only too
        with pytest.raises(ValueError):
            a[...].setflags(write=True)


def test_views_are_zero_copy_and_follow_the_state(in_tmp):
    sim = swarmsim.Simulation(TINY, set={"gMaxTranslationalSpeed": 2})
    x = sim.robots.x
    before = x.copy()
    assert sim.robots.x is x  # the same array every time
    assert not x.flags.owndata
    sim.step(5)
    assert not np.array_equal(x, before)  # the engine moved, the view shows it


def test_sensor_readings_are_consistent(in_tmp):
    # the readings of a step are of the state it sensed: read them in control(), before the
    # step moves and eats
    seen = {}

    class Look:
        def control(self, sensors, actuators, iteration):
            actuators[:, 0] = 1.0
            if iteration == 9:
                seen.update(kind=sensors.kind.copy(), type=sensors.type.copy(),
                            index=sensors.index.copy(), distance=sensors.distance.copy(),
                            alive=sim.tokens.alive.copy(), x=sim.robots.x.copy(),
                            y=sim.robots.y.copy())

    sim = swarmsim.Simulation(TINY, set={"gTokenCount": 60}, controller=Look())
    sim.step(10)
    kind, typ, index, dist = seen["kind"], seen["type"], seen["index"], seen["distance"]
    # the sensors view is the same memory, still holding step 9's readings
    np.testing.assert_array_equal(sim.sensors.distance, dist)
    nothing = kind == swarmsim.HIT_NOTHING
    assert np.all(dist[nothing] == pytest.approx(196.0))
    assert np.all(dist <= 196.0 + 1e-3) and np.all(dist >= 0)
    assert np.all(index[nothing | (kind == swarmsim.HIT_WALL)] == -1)
    robots = kind == swarmsim.HIT_ROBOT
    assert np.all((index[robots] >= 0) & (index[robots] < 4)) and np.all(typ[robots] == -1)
    tokens = kind == swarmsim.HIT_TOKEN
    assert tokens.any()
    # a token hit names a live token of the type it reports
    assert np.all(sim.tokens.type[index[tokens]] == typ[tokens])
    assert np.all(seen["alive"][index[tokens]] == 1)
    # a robot hit lies within range of the robot seeing it (centres: range + 2 radii)
    x, y = seen["x"], seen["y"]
    for robot, ray in zip(*np.nonzero(robots)):
        other = index[robot, ray]
        assert math.hypot(x[robot] - x[other], y[robot] - y[other]) <= 196.0 + 32.0 + 8.0


def test_token_values_follow_the_season(in_tmp):
    sim = swarmsim.Simulation(TINY, set={"gSeasonLength": 5})
    values = sim.token_values()
    np.testing.assert_array_equal(values, np.where(sim.tokens.type == 0, 625.0, -400.0))
    sim.step(5)
    np.testing.assert_array_equal(sim.token_values(), np.where(sim.tokens.type == 1, 625.0, -400.0))


def test_views_outlive_close_and_the_simulation(in_tmp):
    sim = swarmsim.Simulation(TINY)
    sim.step(3)
    x, hits = sim.robots.x, sim.sensors.distance
    last_x, last_hits = x.copy(), hits.copy()
    sim.close()
    with pytest.raises(ValueError, match="closed"):
        sim.robots
    with pytest.raises(ValueError, match="closed"):
        sim.step()
    del sim
    gc.collect()
    # the memory is the run's, kept by the arrays: still the last state
    np.testing.assert_array_equal(x, last_x)
    np.testing.assert_array_equal(hits, last_hits)


def test_sensor_views_hold_each_iterations_readings_at_two_threads(in_tmp):
    # (on two threads a swarm over 256 robots senses the next iteration beside an observe
    # phase that takes its time, here an observer's, into spare storage: the views, taken
    # once, must still show the readings of the iteration just done)
    class Slow:
        def on_step(self, sim):
            time.sleep(0.0003)

    def readings(threads):
        sim = swarmsim.Simulation(WANDER, set={
            "gThreads": threads, "gSnapshots": False, "gWanderCsv": False,
            "gInitialNumberOfRobots": 300, "gScreenWidth": 2048, "gScreenHeight": 2048,
            "gEnvironmentImageFilename": str(ROOT / "data" / "arena_square_2048.png")}, seed=3,
            observers=[Slow()])
        s = sim.sensors
        seen = []
        for _ in range(40):
            sim.step()
            seen.append((s.distance.copy(), s.kind.copy(), s.index.copy()))
        return seen

    one, two = readings(1), readings(2)
    assert len(one) == len(two) == 40
    for k, (a, b) in enumerate(zip(one, two)):
        for x, y in zip(a, b):
            assert np.array_equal(x, y), k
    # and they change from one iteration to the next (else the test proves nothing)
    assert any(not np.array_equal(one[k][0], one[k + 1][0]) for k in range(39))
