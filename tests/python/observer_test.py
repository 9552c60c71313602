"""Python observers: the hooks, their order, early stop, world-level power, exceptions and
Ctrl-C."""

import csv
import json
import os
import signal
import threading

import numpy as np
import pytest
import swarmsim

from conftest import MEDEA, TINY


class Recorder:
    def __init__(self):
        self.events = []

    def on_start(self, sim):
        self.events.append(("start", sim.iteration))

    def on_step(self, sim):
        self.events.append(("step", sim.iteration))

    def on_epoch(self, sim, epoch):
        self.events.append(("epoch", sim.iteration, epoch))

    def on_consume(self, event):
        self.events.append(("consume", event.iteration))

    def on_end(self, sim):
        self.events.append(("end", sim.iteration))


def test_hooks_in_the_engines_order(in_tmp):
    # tiny: 20 iterations, an epoch every 10
    r = Recorder()
    sim = swarmsim.Simulation(TINY, observers=[r])
    sim.run()
    hooks = [e for e in r.events if e[0] != "consume"]
    expected = [("start", 0)]
    for it in range(20):
        expected.append(("step", it))
        if (it + 1) % 10 == 0:
            expected.append(("epoch", it, (it + 1) // 10))
    expected.append(("end", 20))
    assert hooks == expected
    # consumptions come before the step's on_step
    for i, e in enumerate(r.events):
        if e[0] == "consume":
            later = next(x for x in r.events[i:] if x[0] == "step")
            assert later[1] == e[1]


def test_an_observer_with_only_some_hooks(in_tmp):
    class Ends:
        ended = 0

        def on_end(self, sim):
            Ends.ended += 1

    sim = swarmsim.Simulation(TINY, observers=[Ends()])
    sim.run()
    assert Ends.ended == 1


def test_consumptions_match_the_runs_own_log(in_tmp):
    # wander.csv counts the positive and negative tokens eaten per epoch
    counts = {}

    class Counts:
        def on_consume(self, e):
            epoch = e.iteration // 100 + 1
            key = "positive" if e.value > 0 else "negative"
            counts[(epoch, key)] = counts.get((epoch, key), 0) + 1
            assert e.value in (625.0, -400.0) and 0 <= e.robot < 100

    sim = swarmsim.Simulation(os.fspath(TINY), set={"gInitialNumberOfRobots": 12,
                                                   "gTokenCount": 60, "gMaxIt": 300,
                                                   "gLogEpoch": 100}, out="run",
                              observers=[Counts()])
    sim.run()
    sim.close()
    rows = list(csv.DictReader(open(in_tmp / "run" / "wander.csv")))
    assert len(rows) == 3 and sum(counts.values()) > 0
    for row in rows:
        for key in ("positive", "negative"):
            assert counts.get((int(row["epoch"]), key), 0) == int(row[key])


def test_views_in_on_epoch_match_medea_rfs_epoch_log(in_tmp):
    seen = []

    class Sample:
        def on_epoch(self, sim, epoch):
            active = sim.robots.status == 1
            seen.append((sim.iteration, int(active.sum()), float(sim.robots.energy[active].mean())))

    sim = swarmsim.Simulation(MEDEA, set={"gMaxIt": 300, "gLogEpoch": 100}, seed=2, out="run",
                              observers=[Sample()])
    sim.run()
    sim.close()
    rows = list(csv.DictReader(open(in_tmp / "run" / "epochs.csv")))
    assert len(rows) == len(seen) == 3
    for row, (iteration, active, mean_energy) in zip(rows, seen):
        assert int(row["iteration"]) in (iteration, iteration + 1)
        assert int(row["active_robots"]) == active
        assert float(row["mean_energy"]) == pytest.approx(mean_energy, rel=1e-12)


def test_stop_ends_the_run_early_and_complete(in_tmp):
    class StopAt5:
        def on_step(self, sim):
            if sim.iteration == 4:
                sim.stop()

    sim = swarmsim.Simulation(TINY, observers=[StopAt5()], out="run")
    sim.run()
    assert sim.iteration == 5 and sim.finished
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "complete" and record["iterations_done"] == 5
    assert record["stopped_by"] == "stop() from Python" == sim.stopped_by


def test_set_energy_is_seen_by_the_engine(in_tmp):
    class Refill:
        def on_step(self, sim):
            sim.set_energy(0, 1234.5)

    sim = swarmsim.Simulation(TINY, observers=[Refill()])
    sim.step()
    assert sim.robots.energy[0] == 1234.5
    with pytest.raises(IndexError):
        sim.set_energy(4, 1.0)
    with pytest.raises(ValueError):
        sim.set_energy(0, float("inf"))
    assert sim.neighbors(0, 1000.0) == [1, 2, 3]


def test_every_robots_neighbour_lists_are_its_neighbors(in_tmp):
    sim = swarmsim.Simulation(TINY)
    sim.step(3)
    for radius in (0.0, 40.0, 1000.0):
        start, ids = sim.neighbour_lists(radius)
        assert start.dtype == np.int32 and len(start) == 5 and start[0] == 0
        for robot in range(4):
            assert list(ids[start[robot]:start[robot + 1]]) == sim.neighbors(robot, radius)
    assert list(sim.neighbour_lists(1000.0)[1]) == [1, 2, 3, 0, 2, 3, 0, 1, 3, 0, 1, 2]
    with pytest.raises(ValueError):
        sim.neighbour_lists(float("nan"))


def test_an_exception_in_an_observer_propagates_as_itself(in_tmp):
    class Boom(Exception):
        pass

    class Breaks:
        def on_step(self, sim):
            if sim.iteration == 7:
                raise Boom("seven")

    sim = swarmsim.Simulation(TINY, observers=[Breaks()], out="run")
    with pytest.raises(Boom, match="seven"):
        sim.run()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed" and record["error"] == "Boom: seven"
    assert record["iterations_done"] == 7


def test_ctrl_c_interrupts_a_long_run_between_steps(in_tmp):
    # SIGINT while the engine runs (the GIL released): run() stops at the next step's start
    sim = swarmsim.Simulation(TINY, set={"gMaxIt": 100000000}, out="run")
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    timer.join()
    assert 0 < sim.iteration < 100000000
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed"
    assert record["error"] == f"interrupted at iteration {sim.iteration}"


def test_ctrl_c_inside_a_callback_stops_the_run_too(in_tmp):
    class Interrupt:
        def on_step(self, sim):
            if sim.iteration == 10:
                os.kill(os.getpid(), signal.SIGINT)

    sim = swarmsim.Simulation(TINY, set={"gMaxIt": 100000}, observers=[Interrupt()], out="run")
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    assert sim.iteration in (10, 11)
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed" and "interrupt" in record["error"].lower()


def test_season_tokens_and_results_as_a_cpp_observer_sees_them(in_tmp):
    seen = []

    class Look:
        def on_step(self, sim):
            seen.append((sim.iteration, sim.season, sim.positive_type, sim.active_tokens()))

        def on_end(self, sim):
            sim.set_result("python_steps", float(len(seen)))
            sim.set_result("python_nothing", None)

    sim = swarmsim.Simulation(TINY, set={"gSeasonLength": 5}, observers=[Look()], out="run")
    sim.run()
    # seasons of 5 iterations, the positive type alternating 0, 1, 0, 1
    assert [(it, season, positive) for it, season, positive, _ in seen[::5]] == [
        (0, 0, 0), (5, 1, 1), (10, 2, 0), (15, 3, 1)]
    for it, _, _, live in seen:
        assert len(live) == 2 and all(0 <= n <= 10 for n in live)
    assert seen[-1][3] == [int((sim.tokens.alive[sim.tokens.type == t]).sum()) for t in (0, 1)]
    sim.close()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["results"]["python_steps"] == 20 and record["results"]["python_nothing"] is None


@pytest.mark.parametrize("call", ["step", "run", "close"])
def test_a_callback_cannot_step_or_close_its_own_run(in_tmp, call):
    class Reenters:
        def on_step(self, sim):
            getattr(sim, call)()

    sim = swarmsim.Simulation(TINY, observers=[Reenters()], out="run")
    with pytest.raises(RuntimeError, match="the simulation is running"):
        sim.step()
    record = json.loads((in_tmp / "run" / "run.json").read_text())
    assert record["status"] == "failed" and "running" in record["error"]
    sim.close()
    assert sim.closed
