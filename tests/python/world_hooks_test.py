"""Python observers shaping the world through the C++ plugins' hooks (plugin.h's WorldView):
refused edits, rays that no longer see a removed token, a value set mid-run, early stops.

The arranged world (tiny: 256x256 arena, 8 px border wall, robot radius 16, token radius 4,
gTokenValue 625, no seasons): on_start removes every token, puts robot 0 at (60, 128) facing
+x and robots 1-3 at (200, 40), (200, 128), (200, 216); a Python controller drives robot 0
at SPEED px/iteration, the others stand still."""

import json
import math

import numpy as np
import pytest
import swarmsim

from conftest import ROOT, cli_run, TINY

FORAGE = ROOT / "config" / "forage.properties"
SPOTS = [(60, 128), (200, 40), (200, 128), (200, 216)]


class Drive:
    """robot 0 forward at SPEED, every other robot still"""

    def __init__(self, speed):
        self.speed = speed

    def control(self, sensors, actuators, iteration):
        actuators[0, 0] = self.speed


class Arrange:
    """on_start: every token off the floor for good, the robots at SPOTS, then TOKENS
    ({index: (x, y)}) placed"""

    def __init__(self, tokens):
        self.tokens = tokens

    def on_start(self, sim):
        for k in range(len(sim.tokens.x)):
            sim.remove_token(k, -1)
        for r, (x, y) in enumerate(SPOTS):
            sim.teleport_robot(r, x, y, 0)
        for k, (x, y) in self.tokens.items():
            sim.place_token(k, x, y)


def arranged(tokens, speed=0.0, observers=(), **kw):
    return swarmsim.Simulation(TINY, set={"gMaxIt": 50}, controller=Drive(speed),
                               observers=[Arrange(tokens), *observers], **kw)


def test_a_token_placed_on_a_wall_is_refused_with_the_reason(in_tmp):
    seen = {}

    class OnWall:
        def on_start(self, sim):
            sim.remove_token(0, -1)
            with pytest.raises(swarmsim.WorldEditError) as refused:
                sim.place_token(0, 4, 128)  # inside the 8 px border
            seen["error"] = str(refused.value)
            seen["fits"] = (sim.token_fits(4, 128), sim.token_fits(60, 128, -1))

    sim = swarmsim.Simulation(TINY, observers=[OnWall()])
    sim.step()
    assert seen["error"] == ("placeToken: token 0 cannot go to (4, 128): outside the arena, "
                             "on a wall, or over a robot or a token")
    assert issubclass(swarmsim.WorldEditError, RuntimeError)
    # (the refused token stayed off the floor)
    assert sim.tokens.alive[0] == 0


def test_an_uncaught_refused_edit_fails_the_run(in_tmp):
    class Careless:
        def on_step(self, sim):
            if sim.iteration == 3:
                sim.teleport_robot(0, 4, 128, 0)

    sim = swarmsim.Simulation(TINY, observers=[Careless()], out="run")
    with pytest.raises(swarmsim.WorldEditError, match=r"teleportRobot: robot 0 cannot go to"):
        sim.run()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed" and record["iterations_done"] == 3
    assert record["error"].startswith("WorldEditError: teleportRobot: robot 0 cannot go to "
                                      "(4, 128): outside the arena")
    assert record["stopped_by"] is None


def test_a_removed_token_is_never_seen_by_a_ray(in_tmp):
    # token 0 at (100, 120): robot 0's first ray (origin 8 px to its left, (60, 120), along
    # +x) meets its disc at 100 - 4 - 60 = 36 px. Removed in on_step of iteration 0, the
    # sense of 1 on sees through it to robot 2 at (200, 128): 200 - sqrt(16^2 - 8^2) - 60
    class RemoveAt0:
        def on_step(self, sim):
            if sim.iteration == 0:
                sim.remove_token(0, -1)

    sim = arranged({0: (100, 120)}, observers=[RemoveAt0()])
    sim.step()
    s = sim.sensors
    assert (s.kind[0, 0], s.index[0, 0], s.type[0, 0]) == (swarmsim.HIT_TOKEN, 0, 0)
    assert s.distance[0, 0] == pytest.approx(36.0, abs=1e-4)
    for _ in range(20):
        sim.step()
        assert (s.kind[0, 0], s.index[0, 0]) == (swarmsim.HIT_ROBOT, 2)
        assert s.distance[0, 0] == pytest.approx(140 - math.sqrt(192), abs=1e-3)
        assert not np.any((s.kind == swarmsim.HIT_TOKEN) & (s.index == 0))
        assert sim.tokens.alive[0] == 0
    assert sim.active_tokens() == [0, 0]


def test_a_value_set_at_iteration_k_is_what_later_consumptions_credit(in_tmp):
    # robot 0 at x = 60 + 2 (t + 1) after the move of iteration t; a token at x0 is consumed
    # when 60 + 2 (t + 1) > x0 - 20 (robot and token radii): token 0 at 100 at t = 10, token 1
    # at 160 at t = 40. The value is set in on_step of t = 10, after that step's consumption
    events, energies = [], {}

    class Schedule:
        def on_start(self, sim):
            sim.set_respawn_delay(0, -1)  # (no respawn into robot 0's path)
            energies["start"] = float(sim.robots.energy[0])
            assert sim.token_value(0) == 625.0

        def on_consume(self, e):
            events.append((e.iteration, e.robot, e.token_index, e.value))

        def on_step(self, sim):
            if sim.iteration == 10:
                sim.set_token_value(0, 7.5)
                assert sim.token_value(0) == 7.5
                assert np.all(sim.token_values()[sim.tokens.type == 0] == 7.5)
            if sim.iteration in (10, 40):
                energies[sim.iteration] = float(sim.robots.energy[0])

    sim = arranged({0: (100, 128), 1: (160, 128)}, speed=2.0, observers=[Schedule()])
    sim.run()
    assert events == [(10, 0, 0, 625.0), (40, 0, 1, 7.5)]
    assert energies[10] == energies["start"] + 625.0
    assert energies[40] == energies["start"] + 625.0 + 7.5


@pytest.mark.parametrize("hook", ["on_consume", "on_end"])
def test_an_edit_from_on_consume_or_on_end_is_refused(in_tmp, hook):
    errors = []

    class WrongHook:
        def edit(self, sim):
            for call in (lambda: sim.set_token_value(0, 1.0), lambda: sim.stop("late"),
                         lambda: sim.set_robot_colour(0, 0xFF0000)):
                with pytest.raises(swarmsim.WorldEditError) as refused:
                    call()
                errors.append(str(refused.value))

    class OnConsume(WrongHook):
        def on_consume(self, e):
            self.edit(self.sim)

    class OnEnd(WrongHook):
        def on_end(self, sim):
            self.edit(sim)

    observer = OnConsume() if hook == "on_consume" else OnEnd()
    sim = arranged({0: (100, 128)}, speed=2.0, observers=[observer], out="run")
    observer.sim = sim
    sim.run()
    # (one consumption, at iteration 10; one end)
    assert [e.split(":")[0] for e in errors] == ["setTokenValue", "stopRun", "setRobotColour"]
    for e in errors:
        assert e.split(": ", 1)[1] == "the world is edited from onStart, onStep and onEpoch only"
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "complete" and record["stopped_by"] is None
    assert record["iterations_done"] == 50
    assert sim.robots.colour[0] == 0x2060E0 and sim.token_value(0) == 625.0


def test_an_uncaught_edit_from_on_consume_fails_the_run(in_tmp):
    class EditsOnConsume:
        def on_consume(self, e):
            self.sim.set_token_value(0, 1.0)

    observer = EditsOnConsume()
    sim = arranged({0: (100, 128)}, speed=2.0, observers=[observer], out="run")
    observer.sim = sim
    with pytest.raises(swarmsim.WorldEditError, match="setTokenValue"):
        sim.run()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed" and record["iterations_done"] == 10
    assert record["error"] == ("WorldEditError: setTokenValue: the world is edited from "
                               "onStart, onStep and onEpoch only")


def test_an_edit_between_steps_is_refused(in_tmp):
    sim = swarmsim.Simulation(TINY)
    sim.step()
    with pytest.raises(swarmsim.WorldEditError, match="onStart, onStep and onEpoch only"):
        sim.remove_token(0, -1)
    with pytest.raises(swarmsim.WorldEditError, match="stopRun"):
        sim.stop()
    sim.run()
    assert sim.iteration == 20 and sim.stopped_by is None


def test_an_edit_from_the_controller_is_refused(in_tmp):
    class Meddles:
        errors = []

        def control(self, sensors, actuators, iteration):
            with pytest.raises(swarmsim.WorldEditError) as refused:
                self.sim.teleport_robot(0, 128, 128, 0)
            self.errors.append(str(refused.value))

    controller = Meddles()
    sim = swarmsim.Simulation(TINY, controller=controller)
    controller.sim = sim
    sim.step(3)
    assert controller.errors == ["teleportRobot: the world is edited from onStart, onStep and "
                                 "onEpoch only"] * 3


def test_stop_from_an_observer_ends_run_with_stopped_by(in_tmp):
    class StopAt4:
        def on_step(self, sim):
            if sim.iteration == 4:
                sim.stop("enough at 4")
                sim.stop("a second reason")  # (the first counts)

        def on_end(self, sim):
            self.seen = sim.stopped_by

    observer = StopAt4()
    sim = swarmsim.Simulation(TINY, observers=[observer], out="run")
    sim.run()
    assert sim.iteration == 5 and sim.finished and observer.seen == "enough at 4"
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "complete" and record["iterations_done"] == 5
    assert record["stopped_by"] == "enough at 4"
    with pytest.raises(swarmsim.WorldEditError, match="one line, not empty"):
        StopBad = type("StopBad", (), {"on_start": lambda self, s: s.stop("")})
        swarmsim.Simulation(TINY, observers=[StopBad()]).step()


def test_stop_from_on_start_runs_no_step(in_tmp):
    class StopFirst:
        def on_start(self, sim):
            sim.stop("before anything")

    sim = swarmsim.Simulation(TINY, observers=[StopFirst()], out="run")
    sim.step(10)
    assert sim.iteration == 0 and sim.finished
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["iterations_done"] == 0 and record["stopped_by"] == "before anything"


@pytest.mark.parametrize("how", ["run", "step"])
def test_a_cpp_plugins_stop_run_ends_a_python_run_as_the_cli(in_tmp, how):
    # forage stops itself after gForageStopAfter deliveries (WorldView::stopRun)
    sets = {"gForageStopAfter": 25, "gSnapshots": False, "gMaxIt": 4000, "gRandomSeed": 3}
    expected = cli_run(in_tmp, FORAGE, *[f"{k}={str(v).lower()}" for k, v in sets.items()])
    assert expected["stopped_by"].startswith("forage: ")
    assert expected["stopped_by"].endswith(" tokens delivered (gForageStopAfter)")
    assert 100 < expected["iterations_done"] < 4000
    sim = swarmsim.Simulation(FORAGE, set=sets, out="py")
    if how == "run":
        sim.run()
    else:
        sim.step(4000)
    assert sim.finished and sim.iteration == expected["iterations_done"]
    assert sim.stopped_by == expected["stopped_by"]
    assert sim.state_hash() == int(expected["state_hash"], 16)
    sim.close()
    record = json.loads((in_tmp / "py" / "run.json").read_text())
    assert record["status"] == "complete"
    for key in ("stopped_by", "iterations_done", "state_hash"):
        assert record[key] == expected[key]


def test_ground_sensor_and_carried_tokens_as_arrays(in_tmp):
    # forage's floor: e8e8e0 zone 0, f0c870 (the nest) zone 1; robots stand still, so the
    # readings of the last sense are the floor under their centres now
    sim = swarmsim.Simulation(FORAGE, set={"gSnapshots": False, "gMaxIt": 10},
                              controller=Drive(0.0))
    sim.step(2)
    r, s = sim.robots, sim.sensors
    assert r.ground_colour.dtype == np.uint32 and r.ground_zone.dtype == np.int32
    for i in range(len(r.x)):
        colour, zone = int(r.ground_colour[i]), int(r.ground_zone[i])
        assert (colour, zone) in ((0xE8E8E0, 0), (0xF0C870, 1))
        assert colour == sim.ground_colour_at(r.x[i], r.y[i])
        assert zone == sim.ground_zone_at(r.x[i], r.y[i])
    assert np.array_equal(s.ground_zone, r.ground_zone)
    assert np.all(r.carrying == -1) and np.all(sim.tokens.carrier == -1)
    assert not r.carrying.flags.writeable and not sim.tokens.carrier.flags.writeable
    # without a floor image: white, no zone
    tiny = swarmsim.Simulation(TINY)
    tiny.step()
    assert np.all(tiny.robots.ground_colour == 0xFFFFFF) and np.all(tiny.robots.ground_zone == -1)
    assert tiny.ground_colour_at(10, 10) == 0xFFFFFF and tiny.ground_zone_at(10, 10) == -1


def test_robot_colours_are_set_and_read(in_tmp):
    class Paint:
        def on_start(self, sim):
            sim.set_robot_colour(1, 0x00FF00)
            with pytest.raises(swarmsim.WorldEditError, match="is not 0xRRGGBB"):
                sim.set_robot_colour(2, 0x1000000)
            with pytest.raises(swarmsim.WorldEditError, match="is not 0xRRGGBB"):
                sim.set_robot_colour(2, -1)
            with pytest.raises(swarmsim.WorldEditError, match="no robot 9"):
                sim.set_robot_colour(9, 0)

    sim = swarmsim.Simulation(TINY, observers=[Paint()])
    sim.step()
    assert list(sim.robots.colour) == [0x2060E0, 0x00FF00, 0x2060E0, 0x2060E0]


def test_on_carry_sees_forages_pick_ups_as_the_arrays_do(in_tmp):
    # forage's robots pick up tokens and drop them in the nest; a pick-up at t leaves the
    # token with its robot when the observers' on_step of t runs (drops come before pick-ups)
    class Carries:
        def __init__(self):
            self.events, self.checked = [], 0

        def on_carry(self, e):
            self.events.append(e)

        def on_step(self, sim):
            for e in self.events:
                if e.iteration == sim.iteration and e.picked_up:
                    assert sim.robots.carrying[e.robot] == e.token_index
                    assert sim.tokens.carrier[e.token_index] == e.robot
                    assert sim.tokens.alive[e.token_index] == 0
                    self.checked += 1

    observer = Carries()
    sim = swarmsim.Simulation(FORAGE, set={"gSnapshots": False, "gMaxIt": 300},
                              observers=[observer])
    sim.run()
    assert observer.checked > 0 and any(not e.picked_up for e in observer.events)
    assert "CarryEvent(robot=" in repr(observer.events[0])
